# The study's test rig after treatment: rig_before.yaml plus three tuned mass dampers on
# the pump casing, one per direction, each a 2 kg body on a mount tuned to 47 Hz in its
# direction (k = m (2π·47)² = 1.744e5 N/m; damping ratios 0.004 (x), 0.009 (y), 0.011 (z),
# c = 2ζ m ω) and stiff (1e8 N/m, 1e4 N·m/rad) in the others. On the mass-dominated pump
# this reduces the 47 Hz response by about 52 % (x), 60 % (y) and 48 % (z) (the study
# measured 78, 56 and 50 %). `tmdfe simulate cases/study_rig/rig_after.yaml` writes
# after.csv with the same excitation and seed as before.csv.
title: Study rig after treatment (pump on mounts with three tuned absorbers)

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
      top: [0, 0, 0.25]
      drive_end: [0.3, 0, 0.1]
      pump_end: [-0.3, 0, 0.1]
      tmd_x_seat: [0.2, 0, 0]
      tmd_y_seat: [0, 0.2, 0]
      tmd_z_seat: [-0.2, 0, 0]
  tmd_x: {mass: 2, cg: [0.2, 0, 0], inertia: [1.0e-3, 1.0e-3, 1.0e-3]}
  tmd_y: {mass: 2, cg: [0, 0.2, 0], inertia: [1.0e-3, 1.0e-3, 1.0e-3]}
  tmd_z: {mass: 2, cg: [-0.2, 0, 0], inertia: [1.0e-3, 1.0e-3, 1.0e-3]}

mounts:
  - {between: [pump.m1, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  # the absorbers: tuned in one direction, stiff in the others
  - {between: [tmd_x, pump.tmd_x_seat], k: [1.744e5, 1.0e8, 1.0e8, 1.0e4, 1.0e4, 1.0e4],
     c: [4.72, 0, 0]}
  - {between: [tmd_y, pump.tmd_y_seat], k: [1.0e8, 1.744e5, 1.0e8, 1.0e4, 1.0e4, 1.0e4],
     c: [0, 10.63, 0]}
  - {between: [tmd_z, pump.tmd_z_seat], k: [1.0e8, 1.0e8, 1.744e5, 1.0e4, 1.0e4, 1.0e4],
     c: [0, 0, 12.99]}

loads:
  unbalance_47hz:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

measurements:
  after:
    file: after.csv
    sample_rate: 1000
    channels: &accelerometers
      - {column: top_x, at: pump.top, direction: x, quantity: acceleration, scale: 9.80665}
      - {column: top_y, at: pump.top, direction: y, quantity: acceleration, scale: 9.80665}
      - {column: top_z, at: pump.top, direction: z, quantity: acceleration, scale: 9.80665}
      - {column: de_x, at: pump.drive_end, direction: x, quantity: acceleration, scale: 9.80665}
      - {column: de_y, at: pump.drive_end, direction: y, quantity: acceleration, scale: 9.80665}
      - {column: de_z, at: pump.drive_end, direction: z, quantity: acceleration, scale: 9.80665}
      - {column: pe_x, at: pump.pump_end, direction: x, quantity: acceleration, scale: 9.80665}
      - {column: pe_y, at: pump.pump_end, direction: y, quantity: acceleration, scale: 9.80665}
      - {column: pe_z, at: pump.pump_end, direction: z, quantity: acceleration, scale: 9.80665}

analyses:
  - type: simulate
    name: after
    measurement: after
    duration: 20
    tones:
      - {loads: [unbalance_47hz], frequency_hz: 47}
    random:
      - {at: pump, band_hz: [10, 20], psd: [0.01, 0.006, 0.008]}
    noise: 0.002
    seed: 47
  - type: harmonic
    name: running
    loads: [unbalance_47hz]
    frequency_hz: {from: 46, to: 48, points: 3}
    method: direct
    outputs:
      - {at: pump.top, directions: [x, y, z], quantity: acceleration}
      - {at: pump.drive_end, directions: [x, y, z], quantity: acceleration}
      - {at: pump.pump_end, directions: [x, y, z], quantity: acceleration}
