# The study's three cantilever-bar absorbers (seed text §4.2, Figs. 14-16) on the pump of
# cases/study_absorbers.yaml: 6 x 6 mm steel bars screwed into the pump, each carrying a
# steel cylinder of about 0.65 kg (diameter 47 mm, length 47.7 mm, threaded on along the bar).
# Bar 1 vibrates along x, bar 2 along y, bar 3 along z (each bar's y_reference; the bars are
# square, so each also acts in its other bending plane, normal to its axis). All three are
# FE components of the model (Timoshenko beams, rigid tip body, bar mass included), so the
# modal analysis shows them; each bar starts tuned to 47 Hz on a rigid base by the FE bar
# (its length by the study's formula l = (3EI/(M w^2))^(1/3) is printed beside).
# The optimise analysis sizes the three free lengths with Ipopt for the 47 Hz tones under
# a length limit (space at the mounting points) and a root-stress limit. The bounds keep the
# lengths on this side of the pump-absorber resonances: Ipopt's barrier first pulls the
# iterate towards the middle of wide bounds, and a single lightly damped tone has narrow
# minima with resonances between them.
title: Study bar absorbers sized by Ipopt, 65 kg pump, 47 Hz tones

materials:
  steel: {E: 200.0e9, nu: 0.3, rho: 7850, loss_factor: 0.002}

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
      a1: [0, 0, 0.10]
      a2: [0.10, 0, 0]
      a3: [0, 0.10, 0]

mounts:
  - {between: [pump.m1, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, ground], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}

absorbers:
  bar_x:
    type: bar
    at: pump.a1
    axis: [0, 0, 1]
    y_reference: [1, 0, 0]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47}
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}, offset: 0}
  bar_y:
    type: bar
    at: pump.a2
    axis: [1, 0, 0]
    y_reference: [0, 1, 0]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47, plane: y, by: fe}
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}, offset: 0}
  bar_z:
    type: bar
    at: pump.a3
    axis: [0, 1, 0]
    y_reference: [0, 0, 1]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47}
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}, offset: 0}

loads:
  unbalance_47hz:
    - {type: force, at: pump, force: [3.0, 1.8, 2.0], force_phase_deg: [0, 90, 0]}

analyses:
  - {type: modal, modes: 12}
  - type: optimise
    name: sizing
    loads: [unbalance_47hz]
    frequency_hz: {tones: [47]}
    outputs:
      - {at: pump, directions: [x, y, z]}
    variables:
      - {absorber: bar_x, parameter: length, lower: 0.07, upper: 0.09}
      - {absorber: bar_y, parameter: length, lower: 0.07, upper: 0.09}
      - {absorber: bar_z, parameter: length, lower: 0.07, upper: 0.09}
    constraints:
      space: {bar_x: 0.10, bar_y: 0.10, bar_z: 0.10}
      allowable_stress: 250.0e6
      safety_factor: 2
    method: ipopt
