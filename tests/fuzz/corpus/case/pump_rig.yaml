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
#   - deck 2.4 m x 1.6 m, 6 mm steel plate on edge beams and two flat-bar stiffeners, the
#     deck nodes on the beams' tops (node_plane: underside);
#   - cross beams at the root, the props (x = 0.6), the middle, under the pump (x = 1.8) and
#     at the tip;
#   - the depths of the columns, edge beams and cross beams are the values updated by
#     cases/rig_platform.yaml (`type: update`) so that the bare frame has the study's three
#     frequencies within 1 % (the drawing values before updating are noted beside them).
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
  # h of column, edge and cross: the values cases/rig_platform.yaml's update analysis fits to
  # the rap-test frequencies (drawing values 0.06, 0.10, 0.10 m). They are equivalent depths
  # that also absorb what the model leaves out (welds, bolted joints, the floor).
  column: {shape: rect_hollow, b: 0.20, h: 0.05998, t: 0.006}
  edge: {shape: rect_hollow, b: 0.05, h: 0.09121, t: 0.004}
  cross: {shape: rect_hollow, b: 0.05, h: 0.09192, t: 0.004}
  flat80: {shape: rectangle, b: 0.01, h: 0.08}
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
# each bar working across its axis along one direction; free length 80.55 mm, the length that
# tunes the FE bar to 47 Hz on a rigid base (`tune: {frequency_hz: 47}` finds it; the study's
# formula l = (3EI/k)^(1/3) gives 106 mm, see the bar table of `tmdfe run`). The optimise
# analysis below re-sizes them on the flexible rig.
absorbers:
  bar_x:
    type: bar
    at: pump.y_high
    axis: [0, 1, 0]
    y_reference: [1, 0, 0]
    section: {b: 0.006, d: 0.006}
    length: 0.08055
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}}
  bar_y:
    type: bar
    at: pump.x_high
    axis: [1, 0, 0]
    y_reference: [0, 1, 0]
    section: {b: 0.006, d: 0.006}
    length: 0.08055
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}}
  bar_z:
    type: bar
    at: pump.back_high
    axis: [-1, 0, 0]
    y_reference: [0, 0, 1]
    section: {b: 0.006, d: 0.006}
    length: 0.08055
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}}

loads:
  unbalance_47hz:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

analyses:
  - {type: modal, modes: 16}
  # How the rig's modes move with the mounts, the pump and the absorber bars.
  - type: sensitivity
    modes: 12
    parameters:
      - {mounts: all, property: k_z}
      - {mounts: all, property: k_x}
      - {body: pump, property: mass}
      - {region: platform.deck, property: thickness}
      - {section: edge, property: h}
      - {absorber: bar_x, property: length}
      - {absorber: bar_x, property: width}
  # The response to the 47 Hz unbalance with the bars as tuned (direct: exact at every point).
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
  # The bars re-sized on the flexible rig for the 47 Hz tones, as the study did: free length,
  # tip-cylinder length (its mass) and a tip dashpot per bar under the space, root-stress and
  # added-mass limits; each bar's mounting point chosen among three heights by the baseline
  # response; on a Craig-Bampton model of the platform (checked on the full model); and the
  # same design done on a rigid frame (the study's assumption) for comparison. A single tone
  # wants no damping. (The design is narrow-band: RMS over 46/47/48 Hz drops the reductions
  # to about 10/16/33 %; a larger tip mass widens the band.)
  - type: optimise
    name: design
    loads: [unbalance_47hz]
    frequency_hz: {tones: [47]}
    outputs:
      - {at: pump, directions: [x, y, z]}
    objective: rms
    variables:
      - {absorber: bar_x, parameter: length, lower: 0.06, upper: 0.10}
      - {absorber: bar_y, parameter: length, lower: 0.06, upper: 0.10}
      - {absorber: bar_z, parameter: length, lower: 0.06, upper: 0.10}
      - {absorber: bar_x, parameter: tip_length, lower: 0.03, upper: 0.06}
      - {absorber: bar_y, parameter: tip_length, lower: 0.03, upper: 0.06}
      - {absorber: bar_z, parameter: tip_length, lower: 0.03, upper: 0.06}
      - {absorber: bar_x, parameter: damper, lower: 0.0, upper: 20}
      - {absorber: bar_y, parameter: damper, lower: 0.0, upper: 20}
      - {absorber: bar_z, parameter: damper, lower: 0.0, upper: 20}
    constraints:
      space: {bar_x: 0.10, bar_y: 0.10, bar_z: 0.10}
      allowable_stress: 250.0e6
      safety_factor: 2
      mass_budget: 2.4
    method: ipopt
    reduction: {method: craig_bampton, cutoff_hz: 300}
    placement:
      bar_x: [pump.y_high, pump.y_mid, pump.y_low]
      bar_y: [pump.x_high, pump.x_mid, pump.x_low]
      bar_z: [pump.back_high, pump.back_mid, pump.back_low]
    placement_rule: rank
    compare_rigid: true
