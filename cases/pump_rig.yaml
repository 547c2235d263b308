# The flexible-platform rig (default case of `make run`): the study's 65 kg vertical water
# pump, a 6-DOF rigid body on four rubber mounts, on a beam-and-shell cantilevered platform,
# with the study's three cantilever-bar absorbers mounted directly on the pump (its Fig. 16).
# Axes: x along the cantilever, y across, z up; SI units. As in the other cases of this
# project the study's x, y, z values (mounts, forces) go to x, y, z here.
#
# Assumptions (the study gives no drawing of its frame; only its rap-test frequencies:
# 14.8 and 70 Hz vertical, 23.5 Hz along x):
#   - two columns at the root corners (y = -/+0.8 m), 1.0 m tall, rectangular hollow
#     sections wide across (b, along y) and shallow along x (h): their bending along x is
#     the x mode; fixed at the floor;
#   - two vertical props (tube 60 x 4) from the floor to the edge beams at x = 0.6 m;
#   - deck 2.4 m x 1.6 m steel plate on edge beams, two flat-bar stiffeners, cross beams at
#     the root, middle and tip; the deck nodes on the beams' tops (node_plane: underside);
#   - the column depth, the edge-beam depth and the deck thickness are the values updated by
#     cases/rig_platform.yaml (`type: update`) so that the bare frame has the study's three
#     frequencies within 1 %; the drawing values before updating are noted beside them.
#   - the pump: 65 kg (study), a 0.6 m tall, 0.15 m radius cylinder standing on a base plate
#     with four mounts 0.3 m apart, CG 0.35 m above the deck; speed 2820 rpm = 47 Hz (the
#     study misprints 2280), its rotor's gyroscopic coupling in the harmonic analysis.
#   - mounts: a quarter of the study's Table 1 totals each (k 4e5, 9.5e5, 9.5e5 N/m;
#     c 356, 725, 677 N s/m).
#   - unbalance: the study's identified 47 Hz amplitudes (3.0 N x, 1.8 N y, 2.0 N z) at the
#     pump's CG, y 90 degrees behind x (a rotating force).
title: Pump rig - 65 kg pump on mounts on a flexible cantilevered platform, bar absorbers

materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850, loss_factor: 0.002}

sections:
  column: {shape: rect_hollow, b: 0.20, h: 0.06, t: 0.006}   # updated (drawing: h 0.06)
  edge: {shape: rect_hollow, b: 0.05, h: 0.10, t: 0.004}     # updated (drawing: h 0.10)
  flat80: {shape: rectangle, b: 0.01, h: 0.08}
  cross: {shape: rect_hollow, b: 0.05, h: 0.10, t: 0.004}
  prop: {shape: tube, d: 0.06, t: 0.004}

shell_sections:
  deck: {thickness: 0.006, material: steel}                 # updated (drawing: 6 mm)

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
      - {name: cross_mid, x: 1.2, section: cross, material: steel}
      - {name: cross_tip, x: 2.4, section: cross, material: steel}
    root: free
    points:
      c1: [0, -0.8]
      c2: [0, 0.8]
      p1: [0.6, -0.8]
      p2: [0.6, 0.8]
      m1: [1.65, -0.15]
      m2: [1.65, 0.15]
      m3: [1.95, -0.15]
      m4: [1.95, 0.15]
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

bodies:
  pump:
    mass: 65
    cg: [1.8, 0.0, 0.356]
    inertia: [2.32, 2.32, 0.73]   # m (3r^2 + h^2)/12, m r^2/2 of the 0.6 m x 0.15 m cylinder
    # motor armature and impeller spinning about the vertical axis at 2820 rpm (assumed J_p)
    rotor: {polar_inertia: 0.015, axis: [0, 0, 1]}
    points:
      m1: [1.65, -0.15, 0.056]
      m2: [1.65, 0.15, 0.056]
      m3: [1.95, -0.15, 0.056]
      m4: [1.95, 0.15, 0.056]
      # candidate absorber mounting points (drilled holes) at three heights on the +y face
      # (bar_x), the +x face (bar_y) and the -x face (bar_z)
      y_high: [1.8, 0.15, 0.60]
      y_mid: [1.8, 0.15, 0.356]
      y_low: [1.8, 0.15, 0.12]
      x_high: [1.95, 0.0, 0.60]
      x_mid: [1.95, 0.0, 0.356]
      x_low: [1.95, 0.0, 0.12]
      back_high: [1.65, 0.0, 0.60]
      back_mid: [1.65, 0.0, 0.356]
      back_low: [1.65, 0.0, 0.12]

mounts:
  - {between: [pump.m1, platform.m1], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, platform.m2], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, platform.m3], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, platform.m4], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}

# The study's three cantilever bars screwed directly into the pump (its Fig. 16): 6 x 6 mm
# steel, a steel cylinder of about 0.65 kg (47 mm diameter, 47.7 mm long) on the free end,
# each bar working across its axis along one direction; lengths tuned to 47 Hz on a rigid
# base (FE bar). The optimise analysis below re-sizes them on the flexible rig.
absorbers:
  bar_x:
    type: bar
    at: pump.y_high
    axis: [0, 1, 0]
    y_reference: [1, 0, 0]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47}
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}}
  bar_y:
    type: bar
    at: pump.x_high
    axis: [1, 0, 0]
    y_reference: [0, 1, 0]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47}
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}}
  bar_z:
    type: bar
    at: pump.back_high
    axis: [-1, 0, 0]
    y_reference: [0, 0, 1]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47}
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}}

loads:
  unbalance_47hz:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

analyses:
  - {type: modal, modes: 16}
  - type: harmonic
    name: response
    loads: [unbalance_47hz]
    frequency_hz: {from: 5, to: 100, points: 96, include: [47]}
    method: modal
    modes: 60
    spin_hz: 47
    outputs:
      - {at: pump, directions: [x, y, z]}
      - {at: platform.tip, directions: [z]}
