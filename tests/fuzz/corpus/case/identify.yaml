# Force identification on the study rig: the "before" record (before.csv, 9 acceleration
# channels in g) → flat-top spectra → receptance of the pump-on-mounts model at the sensors →
# the x, y, z forces at the pump's centre of gravity per line, 5–60 Hz, by least squares with
# GCV-chosen Tikhonov regularisation. identify_loads.csv is a `type: spectrum` load table.
title: Study rig, force identification from the before record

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

measurements:
  before:
    file: before.csv
    time_column: time_s
    channels:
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
  - type: identify
    name: identify
    measurement: before
    at: pump
    directions: [x, y, z]
    band_hz: [5, 60]
    method: gcv
    noise: 0.002
    tone_relative_threshold: 0.5
