# The study's pump on its four rubber mounts, mounts to ground (rigid foundation), in the
# plane of the centre of gravity so that translations decouple from rotations: the study's
# 3-DOF model (its Eq. 32–35). Totals kx 4e5, ky 9.5e5, kz 9.5e5 N/m; cx 356, cy 725,
# cz 677 N·s/m (Table 1), a quarter per mount. The unbalance tones at 47 Hz are the forces the
# study identified: 3.0 N (x), 1.8 N (y), 2.0 N (z). Check: |x| at 47 Hz under 3.0 N along x
# alone is 5.69e-7 m, the "0.6 µm" the study measured.
title: Pump on four rubber mounts, rigid foundation

bodies:
  pump:
    mass: 65
    cg: [0, 0, 0]
    inertia: [2.32, 2.32, 0.73]
    points:
      m1: [-0.15, -0.15, 0]
      m2: [ 0.15, -0.15, 0]
      m3: [-0.15,  0.15, 0]
      m4: [ 0.15,  0.15, 0]

mounts:
  - {between: [pump.m1, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}

loads:
  unbalance_x:
    - {type: force, at: pump, force: [3.0, 0, 0]}
  unbalance_47hz:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

analyses:
  - {type: modal, modes: 5}
  - type: harmonic
    name: frf_x
    loads: [unbalance_x]
    frequency_hz: {from: 5, to: 100, points: 191, include: [47]}
    method: direct
    outputs:
      - {at: pump, directions: [x, y, z]}
  - type: harmonic
    name: unbalance
    loads: [unbalance_47hz]
    frequency_hz: {from: 5, to: 100, points: 191, resonance_points: 5, include: [47]}
    outputs:
      - {at: pump, directions: [x, y, z], quantity: displacement}
      - {at: pump, directions: [x, y, z], quantity: acceleration}
    rms_band_hz: [25, 55]
    ods_hz: [47]
