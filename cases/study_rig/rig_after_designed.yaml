# The study's test rig after treatment with the bars tmdfe designed: rig_before.yaml plus the
# three cantilever bars of design.yaml at their design values, included from
# bars_designed.yaml (the snippet design.yaml's optimise analysis writes; scripts/study-loop.sh
# copies it here). `tmdfe simulate cases/study_rig/rig_after_designed.yaml` writes
# after_designed.csv with the same excitation and seed as before.csv (the true unbalance
# tones, not the identified ones the design used); evaluate_designed.yaml compares the two.
title: Study rig after treatment with the designed bars (pump on mounts, three cantilever bars)

include: [bars_designed.yaml]

materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850, loss_factor: 0.002}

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
      # the bars' holes (design.yaml)
      y_high: [0, 0.15, 0.25]
      x_high: [0.15, 0, 0.25]
      back_high: [-0.15, 0, 0.25]

mounts:
  - {between: [pump.m1, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}

loads:
  unbalance_47hz:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

measurements:
  after_designed:
    file: after_designed.csv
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
    name: after_designed
    measurement: after_designed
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
