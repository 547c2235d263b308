# The study's 65 kg pump on four rubber mounts (cases/study_absorbers.yaml: a rigid body, a
# lumped 0.65 kg absorber in x, y and z) with one analysis of each kind report.html draws
# from a design study: modes, sensitivities, the frequency response and the absorber design
# over the speed range. The report browser test (tests/study/report_browser_test.py) runs
# it; quick (a few seconds).
title: Pump on mounts with a lumped absorber - report test case

materials:
  steel: {E: 200.0e9, nu: 0.3, rho: 7850}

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

absorbers:
  tmd:
    type: lumped
    at: pump
    mass: 0.65
    directions: [x, y, z]
    k: [6.5e4, 6.5e4, 6.5e4]
    c: [5, 5, 5]

loads:
  unbalance_47hz:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

analyses:
  - {type: modal, modes: 9}
  - type: sensitivity
    modes: 6
    parameters:
      - {mounts: all, property: k_z}
      - {mounts: all, property: k_x}
      - {body: pump, property: mass}
  - type: harmonic
    name: response
    loads: [unbalance_47hz]
    frequency_hz: {from: 2, to: 100, points: 99, include: [47]}
    outputs:
      - {at: pump, directions: [x, y, z]}
  - type: optimise
    name: design
    loads: [unbalance_47hz]
    speed_hz: {nominal: 47, range_percent: 4, points: 5}
    outputs:
      - {at: pump, directions: [x, y, z]}
    objective: rms
    variables:
      - {absorber: tmd, parameter: k_x, lower: 1.0e4, upper: 2.0e5}
      - {absorber: tmd, parameter: c_x, lower: 0.01, upper: 100}
      - {absorber: tmd, parameter: k_y, lower: 1.0e4, upper: 2.0e5}
      - {absorber: tmd, parameter: c_y, lower: 0.01, upper: 100}
      - {absorber: tmd, parameter: k_z, lower: 1.0e4, upper: 2.0e5}
      - {absorber: tmd, parameter: c_z, lower: 0.01, upper: 100}
    method: ipopt
