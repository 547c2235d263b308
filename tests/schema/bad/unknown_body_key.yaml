# Bad key (tests/schema/): centre for cg
materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  flat: {shape: rectangle, b: 0.010, h: 0.020}
nodes:
  root: [0, 0, 0]
  tip: [1.0, 0, 0]
members:
  - {from: root, to: tip, section: flat, material: steel, elements: 20}
supports:
  - {nodes: [root], fix: all}
bodies:
  pump: {mass: 65, centre: [1, 0, 0.3], inertia: [1, 1, 1]}
analyses:
  - {type: modal, modes: 8}
