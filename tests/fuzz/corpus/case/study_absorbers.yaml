# The study's absorber design (seed text §3.3, Tables 3, 4 and 6) on its rig: the 65 kg
# pump on four rubber mounts on a rigid foundation (as cases/pump_on_mounts.yaml), the
# unbalance tones identified at 47 Hz (3.0 N x, 1.8 N y, 2.0 N z), and one absorber of mass
# ratio 0.01 (0.65 kg) at the pump's centre of gravity, moving along x, y and z with its own
# spring and dashpot per direction: the study's two-mass model (its Eq. 36). The optimise
# analysis finds k and c per direction (the study used MATLAB's fminsearch: here Ipopt and
# Nelder-Mead side by side), sizes the 6 x 6 mm steel cantilever bars for those stiffnesses by
# the study's formula l = (3EI/k)^(1/3) and by the FE bar with a real 0.65 kg tip, and prints
# the before/after amplitudes per direction (Table 4 form).
#
# Closed form for a single tone: an absorber tuned to the forcing frequency, k = m (2π·47)² =
# 5.6686e4 N/m, with no damping cancels the response at its point, so the optimum puts c at
# its lower bound. The absorber values given below are only the optimiser's start: above the
# tuning, since between a start below it and the optimum lies the resonance of the pump
# with the absorber (a local optimiser started there runs away from the optimum).
title: Study absorber design, 65 kg pump, mass ratio 0.01, 47 Hz tones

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
  - {type: modal, modes: 8}
  - type: optimise
    name: design
    loads: [unbalance_47hz]
    frequency_hz: {tones: [47]}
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
    method: both
    size_bars: {section: {b: 0.006, d: 0.006}, material: steel, tip_mass: 0.65}
