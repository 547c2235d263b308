# Before/after evaluation on the study rig as the study does it: both records band-passed by
# a 3rd-order Butterworth 25–55 Hz filter applied forward (causal), band RMS per channel
# (the first 0.5 s left out: filter start-up), the amplitude at the 47 Hz running speed, and
# the reductions 100 (1 − after/before). The model is the untreated rig (needed by every
# case file; the evaluation itself uses only the records).
title: Study rig, before/after evaluation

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

  after:
    file: after.csv
    time_column: time_s
    channels: *accelerometers

analyses:
  - type: evaluate
    name: evaluate
    before: before
    after: after
    band_hz: [25, 55]
    order: 3
    zero_phase: false
    running_hz: 47
    skip_s: 0.5
