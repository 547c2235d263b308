# Bad key (tests/schema/): secton for section
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  flat: {shape: rectangle, b: 0.010, h: 0.020}
nodes:
  root: [0, 0, 0]
  tip: [1.0, 0, 0]
members:
  - {from: root, to: tip, secton: flat, material: steel, elements: 20}
supports:
  - {nodes: [root], fix: all}
analyses:
  - {type: modal, modes: 8}
