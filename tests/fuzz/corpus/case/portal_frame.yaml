# A 3D portal frame (two bays of columns, 4 m × 1 m in plan, 3 m high) carrying a 400 kg
# machine on four mounts on its top beams. Column feet clamped.
title: Portal frame with a machine on four mounts

materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}
sections:
  column: {shape: i_section, b: 0.10, h: 0.20, tw: 0.0056, tf: 0.0085}
  beam:   {shape: i_section, b: 0.10, h: 0.20, tw: 0.0056, tf: 0.0085}
  tie:    {shape: tube, d: 0.0603, t: 0.004}
nodes:
  F1: [0, 0, 0]
  F2: [4, 0, 0]
  F3: [0, 1, 0]
  F4: [4, 1, 0]
  T1: [0, 0, 3]
  T2: [4, 0, 3]
  T3: [0, 1, 3]
  T4: [4, 1, 3]
  S1: [1.5, 0, 3]
  S2: [2.5, 0, 3]
  S3: [1.5, 1, 3]
  S4: [2.5, 1, 3]
members:
  - {from: F1, to: T1, section: column, material: steel, elements: 6, up: [1, 0, 0]}
  - {from: F2, to: T2, section: column, material: steel, elements: 6, up: [1, 0, 0]}
  - {from: F3, to: T3, section: column, material: steel, elements: 6, up: [1, 0, 0]}
  - {from: F4, to: T4, section: column, material: steel, elements: 6, up: [1, 0, 0]}
  - {from: T1, to: S1, section: beam, material: steel, elements: 3}
  - {from: S1, to: S2, section: beam, material: steel, elements: 2}
  - {from: S2, to: T2, section: beam, material: steel, elements: 3}
  - {from: T3, to: S3, section: beam, material: steel, elements: 3}
  - {from: S3, to: S4, section: beam, material: steel, elements: 2}
  - {from: S4, to: T4, section: beam, material: steel, elements: 3}
  - {from: T1, to: T3, section: tie, material: steel, elements: 2}
  - {from: T2, to: T4, section: tie, material: steel, elements: 2}
node_sets:
  feet: [F1, F2, F3, F4]
supports:
  - {nodes: [feet], fix: all}
bodies:
  machine:
    mass: 400
    cg: [2.0, 0.5, 3.45]
    inertia: [[40, 0, 0], [0, 60, 0], [0, 0, 80]]
    points:
      a: [1.5, 0, 3.1]
      b: [2.5, 0, 3.1]
      c: [1.5, 1, 3.1]
      d: [2.5, 1, 3.1]
mounts:
  - {between: [machine.a, S1], k: [4e5, 4e5, 1.2e6], c: [400, 400, 1200]}
  - {between: [machine.b, S2], k: [4e5, 4e5, 1.2e6], c: [400, 400, 1200]}
  - {between: [machine.c, S3], k: [4e5, 4e5, 1.2e6], c: [400, 400, 1200]}
  - {between: [machine.d, S4], k: [4e5, 4e5, 1.2e6], c: [400, 400, 1200]}
analyses:
  - {type: modal, modes: 15}
