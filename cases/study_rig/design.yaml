# The study's loop, design step: the untreated rig of rig_before.yaml (the 65 kg pump on its
# four rubber mounts to ground, the frame rigid as the study assumes) under the forces
# identify.yaml finds in before.csv (identified_loads.yaml, included), with the study's three
# 6 x 6 mm steel cantilever bars with tip cylinders screwed into the casing (as in
# cases/pump_rig.yaml: bar_x works along x, bar_y along y, bar_z along z, each in the tuned
# plane of its square section). The optimise analysis `bars` sizes their free lengths and tip
# cylinders for the lowest RMS displacement at the three sensors over the speed range
# 46-48 Hz (47 Hz +/- 2 %). `tmdfe run` writes bars_designed.yaml, the designed bars as a
# case snippet, which rig_after_designed.yaml includes (scripts/study-loop.sh copies it here).
# Axes as in every case of this project: the study's x, y, z (its Table 1 mount rates, its
# forces) are our x, y, z, with z up (README.md in this folder).
title: Study rig, bar absorbers designed for the identified forces over 46-48 Hz

include: [identified_loads.yaml]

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
      # drilled holes for the bars, at the height of the top sensor on the +y, +x, -x faces
      y_high: [0, 0.15, 0.25]
      x_high: [0.15, 0, 0.25]
      back_high: [-0.15, 0, 0.25]

mounts:
  - {between: [pump.m1, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}

# Start: 0.65 kg tips (47 mm diameter, 47.7 mm long: the study's 1 % mass ratio each) on
# 78.3 mm free lengths, the FE bar on a rigid base tuned to 48.5 Hz, above the speed range. On
# the mass-like pump (its mount modes are at 12-19 Hz) an undamped absorber tuned to f_a
# leaves a resonance at about f_a (1 + mu/2), just above the notch: tuned to 47 Hz
# (80.55 mm) that resonance falls inside 46-48 Hz, the start is worse than no absorber and
# the local optimiser ends at bars detuned far from the range (61 and 30 Hz, 3 % better than
# no absorber); from above the range it reaches the local optimum just above 48 Hz. Root
# stresses at the design are about 9 MPa (printed in the design table), far below a
# 125 MPa allowable, so the stress constraint at every frequency is left out.
absorbers:
  bar_x:
    type: bar
    at: pump.y_high
    axis: [0, 1, 0]
    y_reference: [1, 0, 0]
    section: {b: 0.006, d: 0.006}
    length: 0.0783
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}}
  bar_y:
    type: bar
    at: pump.x_high
    axis: [1, 0, 0]
    y_reference: [0, 1, 0]
    section: {b: 0.006, d: 0.006}
    length: 0.0783
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}}
  bar_z:
    type: bar
    at: pump.back_high
    axis: [-1, 0, 0]
    y_reference: [0, 0, 1]
    section: {b: 0.006, d: 0.006}
    length: 0.0783
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}}

analyses:
  - type: optimise
    name: bars
    loads: [identified]
    frequency_hz: {from: 46, to: 48, points: 11}
    outputs:
      - {at: pump.top, directions: [x, y, z]}
      - {at: pump.drive_end, directions: [x, y, z]}
      - {at: pump.pump_end, directions: [x, y, z]}
    objective: rms
    variables:
      - {absorber: bar_x, parameter: length, lower: 0.06, upper: 0.10}
      - {absorber: bar_y, parameter: length, lower: 0.06, upper: 0.10}
      - {absorber: bar_z, parameter: length, lower: 0.06, upper: 0.10}
      - {absorber: bar_x, parameter: tip_length, lower: 0.03, upper: 0.06}
      - {absorber: bar_y, parameter: tip_length, lower: 0.03, upper: 0.06}
      - {absorber: bar_z, parameter: tip_length, lower: 0.03, upper: 0.06}
    constraints:
      space: {bar_x: 0.10, bar_y: 0.10, bar_z: 0.10}
      mass_budget: 2.4
    method: ipopt
