# Placement tests: the study's pump on four mounts to ground (mounts in the CG plane, so
# translations and rotations decouple), two bars with candidate mounting points. The load
# is a 47 Hz moment about z plus a force along x: along y a point at x from the CG moves
# θz·x, so for bar_y (working direction y) the candidate farthest from the CG along x has
# the largest baseline response (pump.far: 0.3 m, six times pump.near's 0.05 m).
title: Bar placement among candidate points (tests)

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
      top: [0, 0, 0.25]
      near: [0.05, 0, 0]
      mid: [0.15, 0, 0]
      far: [0.30, 0, 0]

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
    at: pump.near
    axis: [1, 0, 0]
    y_reference: [0, 1, 0]
    section: {b: 0.006, d: 0.006}
    tune: {frequency_hz: 47}
    material: steel
    tip: {cylinder: {diameter: 0.047, length: 0.0477}, offset: 0}

loads:
  turning_47hz:
    - {type: force, at: pump, force: [3.0, 0, 0], moment: [0, 0, 1.0]}

analyses:
  - type: optimise
    name: ranked
    loads: [turning_47hz]
    frequency_hz: {tones: [47]}
    outputs:
      - {at: pump.far, directions: [x, y]}
    variables:
      - {absorber: bar_x, parameter: length, lower: 0.07, upper: 0.09}
      - {absorber: bar_y, parameter: length, lower: 0.07, upper: 0.09}
    constraints: {allowable_stress: 250.0e6, safety_factor: 2}
    placement:
      bar_x: [pump.a1, pump.top]
      bar_y: [pump.near, pump.mid, pump.far]
    placement_rule: rank
  - type: optimise
    name: enumerated
    loads: [turning_47hz]
    frequency_hz: {tones: [47]}
    outputs:
      - {at: pump.far, directions: [x, y]}
    variables:
      - {absorber: bar_x, parameter: length, lower: 0.07, upper: 0.09}
      - {absorber: bar_y, parameter: length, lower: 0.07, upper: 0.09}
    constraints: {allowable_stress: 250.0e6, safety_factor: 2}
    placement:
      bar_x: [pump.a1, pump.top]
      bar_y: [pump.near, pump.far]
    placement_rule: enumerate
