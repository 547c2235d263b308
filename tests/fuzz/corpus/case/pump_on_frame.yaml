# Default case (`make run`): the study's 65 kg vertical water pump on four rubber mounts,
# carried by a steel frame cantilevered from a wall. Axes: x along the cantilever, y across
# it, z vertical; SI units. Mount stiffness and damping per mount are a quarter of the
# study's totals (Table 1: kx 4e5, ky 9.5e5, kz 9.5e5 N/m; cx 356, cy 725, cz 677 N·s/m).
# Later issues grow this into the flexible-platform rig (deck shell, absorbers, harmonic).
title: Pump on four rubber mounts on a cantilevered frame

materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}

sections:
  rhs60: {shape: rect_hollow, b: 0.06, h: 0.06, t: 0.004}
  rhs40: {shape: rect_hollow, b: 0.04, h: 0.04, t: 0.003}

nodes:
  W1: [0.0, -0.30, 0.0]     # wall (clamped)
  W2: [0.0,  0.30, 0.0]
  A1: [0.8, -0.30, 0.0]     # inner cross member
  A2: [0.8,  0.30, 0.0]
  B1: [1.2, -0.30, 0.0]     # tip cross member
  B2: [1.2,  0.30, 0.0]
  P1: [0.8, -0.15, 0.0]     # mount seats on the cross members
  P2: [0.8,  0.15, 0.0]
  P3: [1.2, -0.15, 0.0]
  P4: [1.2,  0.15, 0.0]

members:
  - {name: side1, from: W1, to: A1, section: rhs60, material: steel, elements: 8}
  - {name: side1_tip, from: A1, to: B1, section: rhs60, material: steel, elements: 4}
  - {name: side2, from: W2, to: A2, section: rhs60, material: steel, elements: 8}
  - {name: side2_tip, from: A2, to: B2, section: rhs60, material: steel, elements: 4}
  - {name: cross_a1, from: A1, to: P1, section: rhs40, material: steel, elements: 2, up: [0, 0, 1]}
  - {name: cross_a, from: P1, to: P2, section: rhs40, material: steel, elements: 3, up: [0, 0, 1]}
  - {name: cross_a2, from: P2, to: A2, section: rhs40, material: steel, elements: 2, up: [0, 0, 1]}
  - {name: cross_b1, from: B1, to: P3, section: rhs40, material: steel, elements: 2, up: [0, 0, 1]}
  - {name: cross_b, from: P3, to: P4, section: rhs40, material: steel, elements: 3, up: [0, 0, 1]}
  - {name: cross_b2, from: P4, to: B2, section: rhs40, material: steel, elements: 2, up: [0, 0, 1]}

supports:
  - {nodes: [W1, W2], fix: all}

bodies:
  # Pump-motor assembly with its base plate: 65 kg, CG 0.30 m above the mount plane; inertia
  # of a 0.6 m tall, 0.15 m radius cylinder about its CG.
  pump:
    mass: 65
    cg: [1.0, 0.0, 0.35]
    inertia: [2.32, 2.32, 0.73]
    points:
      m1: [0.8, -0.15, 0.05]
      m2: [0.8,  0.15, 0.05]
      m3: [1.2, -0.15, 0.05]
      m4: [1.2,  0.15, 0.05]

mounts:
  - {between: [pump.m1, P1], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, P2], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, P3], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, P4], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}

loads:
  # The study's identified unbalance forces at the 47 Hz running speed (2820 rpm).
  unbalance:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

analyses:
  - {type: modal, modes: 12}
  - {type: static, name: dead_weight, gravity: [0, 0, -9.81],
     outputs: [{at: pump, directions: [x, y, z]}]}
  - type: harmonic
    name: unbalance
    loads: [unbalance]
    frequency_hz: {from: 2, to: 100, points: 197, resonance_points: 5, include: [47]}
    outputs:
      - {at: pump, directions: [x, y, z]}
    rms_band_hz: [25, 55]
    ods_hz: [47]
