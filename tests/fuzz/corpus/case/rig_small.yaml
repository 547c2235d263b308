# Coarse pump-on-platform rig for the reduced design loop tests: cases/platform_modal.yaml
# at element_size 0.2 with the three study bars (cases/study_bars_ipopt.yaml) mounted on the
# pump, one per direction, each tuned to 47 Hz on a rigid base. The optimise analysis sizes
# the three free lengths for the 47 Hz unbalance on a Craig–Bampton model of the platform
# and compares with the design on the rigid-frame model (platform held: pump on its mounts
# to ground). The bars have 4 elements each (8 by default) to keep the tests fast.
title: Coarse pump rig with three bars (reduced design loop tests)

materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850, loss_factor: 0.002}

sections:
  rhs120: {shape: rect_hollow, b: 0.06, h: 0.12, t: 0.004}
  flat80: {shape: rectangle, b: 0.01, h: 0.08}
  rhs100: {shape: rect_hollow, b: 0.05, h: 0.10, t: 0.004}
  tube60: {shape: tube, d: 0.06, t: 0.004}

shell_sections:
  plate6: {thickness: 0.006, material: steel}

platforms:
  platform:
    length: 2.4
    width: 1.6
    origin: [0, 0, 0]
    shell: plate6
    element_size: 0.2
    node_plane: underside
    edge_beams: {section: rhs120, material: steel}
    stiffeners:
      - {name: stiffener_neg, y: -0.4, section: flat80, material: steel}
      - {name: stiffener_pos, y: 0.4, section: flat80, material: steel}
    cross_beams:
      - {name: cross_mid, x: 1.2, section: rhs100, material: steel}
      - {name: cross_tip, x: 2.4, section: rhs100, material: steel}
    braces:
      - {name: brace_neg, wall_point: [0, -0.8, -1.0], x: 1.2, y: -0.8, section: tube60,
         material: steel, elements: 3}
      - {name: brace_pos, wall_point: [0, 0.8, -1.0], x: 1.2, y: 0.8, section: tube60,
         material: steel, elements: 3}
    root: edge
    points:
      m1: [1.65, -0.15]
      m2: [1.65, 0.15]
      m3: [1.95, -0.15]
      m4: [1.95, 0.15]
      tip: [2.4, 0]

bodies:
  pump:
    mass: 65
    cg: [1.8, 0.0, 0.356]
    inertia: [2.32, 2.32, 0.73]
    points:
      m1: [1.65, -0.15, 0.056]
      m2: [1.65, 0.15, 0.056]
      m3: [1.95, -0.15, 0.056]
      m4: [1.95, 0.15, 0.056]
      a1: [1.8, 0.0, 0.656]
      a2: [1.95, 0.0, 0.356]
      a3: [1.8, 0.15, 0.356]

mounts:
  - {between: [pump.m1, platform.m1], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, platform.m2], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, platform.m3], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, platform.m4], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}

absorbers:
  bar_x:
    type: bar
    at: pump.a1
    axis: [0, 0, 1]
    y_reference: [1, 0, 0]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47}
    material: steel
    elements: 4
    tip: {cylinder: {diameter: 0.047, length: 0.0477}, offset: 0}
  bar_y:
    type: bar
    at: pump.a2
    axis: [1, 0, 0]
    y_reference: [0, 1, 0]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47}
    material: steel
    elements: 4
    tip: {cylinder: {diameter: 0.047, length: 0.0477}, offset: 0}
  bar_z:
    type: bar
    at: pump.a3
    axis: [0, 1, 0]
    y_reference: [0, 0, 1]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47}
    material: steel
    elements: 4
    tip: {cylinder: {diameter: 0.047, length: 0.0477}, offset: 0}

loads:
  unbalance_47hz:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

analyses:
  - type: optimise
    name: sizing
    loads: [unbalance_47hz]
    frequency_hz: {tones: [47]}
    outputs:
      - {at: pump, directions: [x, y, z]}
    variables:
      - {absorber: bar_x, parameter: length, lower: 0.07, upper: 0.09}
      - {absorber: bar_y, parameter: length, lower: 0.07, upper: 0.09}
      - {absorber: bar_z, parameter: length, lower: 0.07, upper: 0.09}
    constraints:
      space: {bar_x: 0.10, bar_y: 0.10, bar_z: 0.10}
      allowable_stress: 250.0e6
      safety_factor: 2
    method: ipopt
    reduction: {method: craig_bampton, cutoff_hz: 150}
    compare_rigid: true
