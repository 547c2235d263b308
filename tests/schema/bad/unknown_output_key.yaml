# Bad key (tests/schema/): direction for directions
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
loads:
  shaker:
    - {type: force, at: tip, force: [0, 0, 10]}
analyses:
  - type: harmonic
    loads: [shaker]
    frequency_hz: {from: 1, to: 50, points: 50}
    outputs:
      - {at: tip, direction: [z]}
