# Square-section steel cantilever for the sensitivity analysis end to end: bending in y and z
# are repeated eigenvalues (the cluster warning); E and ρ of the only member give the closed
# forms (p/f)(∂f/∂p) = +1/2 and −1/2 for every mode; the section depth h splits the pairs.
title: Square cantilever, sensitivities

materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  square: {shape: rectangle, b: 0.02, h: 0.02}
nodes:
  root: [0, 0, 0]
  tip: [1.0, 0, 0]
members:
  - {name: arm, from: root, to: tip, section: square, material: steel, elements: 12}
supports:
  - {nodes: [root], fix: all}
analyses:
  - type: sensitivity
    name: sens
    modes: 6
    parameters:
      - {region: arm, property: E}
      - {region: arm, property: rho}
      - {section: square, property: h}
