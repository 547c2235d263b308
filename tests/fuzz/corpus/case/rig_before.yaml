# The study's test rig before treatment: the 65 kg pump on its four rubber mounts
# (cases/pump_on_mounts.yaml) with three triaxial accelerometers (in g) on its casing.
# `tmdfe simulate cases/study_rig/rig_before.yaml` writes before.csv: the unbalance tones
# 3.0 N (x), 1.8 N (y), 2.0 N (z) at 47 Hz, unstable-flow forces of 10–20 Hz and sensor
# noise, 20 s at 1 kHz, seed 47.
title: Study rig before treatment (pump on mounts)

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

mounts:
  - {between: [pump.m1, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}

loads:
  unbalance_47hz:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

measurements:
  before:
    file: before.csv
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
    name: before
    measurement: before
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
