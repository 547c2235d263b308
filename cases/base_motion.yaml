# The pump on its frame (as cases/pump_on_frame.yaml: 65 kg on four rubber mounts on a steel
# frame cantilevered from a wall) with its excitation arriving through the supports: the wall
# vibrates vertically at 47 Hz, driven by a neighbouring machine running at the pump's own
# speed, with an acceleration amplitude of 0.05 m/s^2 (about 0.6 um). Both feet move together
# (supports: all, the relative formulation: the load is -M r a on every mass), or only the
# foot W2 moves (direct partitioning of the supported DOFs). The harmonic analysis reports the
# pump's absolute and relative (to the wall) motion; the optimise analysis designs a 2 kg
# absorber on the pump's vertical axis against the wall motion over 45-49 Hz (the
# neighbour's speed varies; a single tone would put the damping at its lower bound and the
# design on a knife edge). Runs in a few seconds.
title: Pump on a cantilevered frame, wall vibrating at 47 Hz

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

absorbers:
  tmd: {type: lumped, at: pump, mass: 2.0, directions: [z], k: [1.9e5], c: [20]}

loads:
  wall_47hz:
    - {type: base_motion, quantity: acceleration, directions: [z], amplitude: [0.05]}
  one_foot:
    - {type: base_motion, supports: [W2], quantity: acceleration, directions: [z],
       amplitude: [0.05]}

analyses:
  - {type: modal, modes: 12}
  - type: harmonic
    name: wall
    loads: [wall_47hz]
    frequency_hz: {from: 5, to: 100, points: 96, include: [47]}
    method: direct
    outputs:
      - {at: pump, directions: [x, z], quantity: acceleration}
      - {at: pump, directions: [z], quantity: displacement, motion: relative}
      - {at: B2, directions: [z], quantity: acceleration}
  - type: harmonic
    name: foot
    loads: [one_foot]
    frequency_hz: {from: 5, to: 100, points: 96, include: [47]}
    method: direct
    outputs:
      - {at: pump, directions: [z, rx], quantity: acceleration}
  - type: optimise
    name: design
    loads: [wall_47hz]
    frequency_hz: {from: 45, to: 49, points: 9}
    outputs:
      - {at: pump, directions: [z]}
    objective: rms
    variables:
      - {absorber: tmd, parameter: k_z, lower: 5.0e4, upper: 5.0e5}
      - {absorber: tmd, parameter: c_z, lower: 0.1, upper: 500}
    starts: {space_filling: 0}
    method: ipopt
