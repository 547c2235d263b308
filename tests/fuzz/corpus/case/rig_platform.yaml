# The bare frame of the pump rig (cases/pump_rig.yaml) before the pump is mounted: the
# study's rap test found 14.8 and 70 Hz vertical and 23.5 Hz along x (seed text, Table 2).
# `type: update` fits the depths of the columns, edge beams and cross beams (Ipopt
# least squares on the frequencies, analytic sensitivities) starting from the drawing
# values below; the updated values are the ones cases/pump_rig.yaml uses (a test checks that
# they agree). Geometry and assumptions as in cases/pump_rig.yaml.
title: Pump rig frame (bare) - model updating to the rap-test frequencies

materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850, loss_factor: 0.002}

sections:
  column: {shape: rect_hollow, b: 0.20, h: 0.06, t: 0.006}
  edge: {shape: rect_hollow, b: 0.05, h: 0.10, t: 0.004}
  flat80: {shape: rectangle, b: 0.01, h: 0.08}
  cross: {shape: rect_hollow, b: 0.05, h: 0.10, t: 0.004}
  prop: {shape: tube, d: 0.06, t: 0.004}

shell_sections:
  deck: {thickness: 0.006, material: steel}

platforms:
  platform:
    length: 2.4
    width: 1.6
    shell: deck
    element_size: 0.1
    node_plane: underside
    edge_beams: {section: edge, material: steel}
    stiffeners:
      - {name: stiffener_neg, y: -0.4, section: flat80, material: steel}
      - {name: stiffener_pos, y: 0.4, section: flat80, material: steel}
    cross_beams:
      - {name: cross_root, x: 0.0, section: cross, material: steel}
      - {name: cross_prop, x: 0.6, section: cross, material: steel}
      - {name: cross_mid, x: 1.2, section: cross, material: steel}
      - {name: cross_pump, x: 1.8, section: cross, material: steel}
      - {name: cross_tip, x: 2.4, section: cross, material: steel}
    root: free
    points:
      c1: [0, -0.8]
      c2: [0, 0.8]
      p1: [0.6, -0.8]
      p2: [0.6, 0.8]
      tip: [2.4, 0]

nodes:
  F1: [0, -0.8, -1.0]     # column feet
  F2: [0, 0.8, -1.0]
  G1: [0.6, -0.8, -1.0]   # prop feet
  G2: [0.6, 0.8, -1.0]

members:
  - {name: column_neg, from: F1, to: platform.c1, section: column, material: steel, elements: 10, up: [1, 0, 0]}
  - {name: column_pos, from: F2, to: platform.c2, section: column, material: steel, elements: 10, up: [1, 0, 0]}
  - {name: prop_neg, from: G1, to: platform.p1, section: prop, material: steel, elements: 6, up: [1, 0, 0]}
  - {name: prop_pos, from: G2, to: platform.p2, section: prop, material: steel, elements: 6, up: [1, 0, 0]}

supports:
  - {nodes: [F1, F2, G1, G2], fix: all}

analyses:
  - {type: modal, modes: 12}
  - type: sensitivity
    modes: 10
    parameters:
      - {section: column, property: h}
      - {section: edge, property: h}
      - {section: cross, property: h}
      - {section: flat80, property: h}
      - {region: platform.deck, property: thickness}
      - {section: prop, property: d}
  - type: update
    modes: 12
    parameters:
      - {section: column, property: h, lower: 0.04, upper: 0.12}
      - {section: edge, property: h, lower: 0.06, upper: 0.20}
      - {section: cross, property: h, lower: 0.06, upper: 0.20}
    targets:
      - {frequency_hz: 14.8, direction: z, order: 1}
      - {frequency_hz: 70.0, direction: z, order: 2}
      - {frequency_hz: 23.5, direction: x, order: 1}
