# Bad key (tests/schema/): t is a key of tube, not circle
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  flat: {shape: circle, d: 0.02, t: 0.001}
nodes:
  root: [0, 0, 0]
  tip: [1.0, 0, 0]
members:
  - {from: root, to: tip, section: flat, material: steel, elements: 20}
supports:
  - {nodes: [root], fix: all}
analyses:
  - {type: modal, modes: 8}
