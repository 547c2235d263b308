# A fan set - motor and overhung impeller on one horizontal shaft along x - on four rubber
# mounts to a rigid floor: the Campbell diagram of its six rigid-body modes from standstill to
# 60 Hz (3600 rpm), with the 1x (unbalance) and 2x (misalignment) excitation lines.
#   - body: 80 kg, CG 0.25 m above the mount plane (so the lateral translations rock with the
#     tilts), inertia 1.2 kg m^2 about the shaft and 3.0 / 3.2 across it (about y / z).
#   - rotor: the impeller and armature, J_p = 0.9 kg m^2 about +x (part of the body's
#     inertia): its gyroscopic moment couples pitch (about y) and yaw (about z), splitting
#     them into a backward whirl that falls and a forward whirl that rises with speed.
#   - mounts: 1.5e5 N/m across, 4e5 N/m vertical each, viscous c about 3 % of critical.
title: Fan set on four rubber mounts - Campbell diagram

bodies:
  fan:
    mass: 80
    cg: [0, 0, 0.25]
    inertia: [1.2, 3.0, 3.2]
    rotor: {polar_inertia: 0.9, axis: [1, 0, 0]}
    points:
      m1: [-0.35, -0.2, 0]
      m2: [ 0.35, -0.2, 0]
      m3: [-0.35,  0.2, 0]
      m4: [ 0.35,  0.2, 0]

mounts:
  - {between: [fan.m1, ground], k: [1.5e5, 1.5e5, 4.0e5], c: [120, 120, 320]}
  - {between: [fan.m2, ground], k: [1.5e5, 1.5e5, 4.0e5], c: [120, 120, 320]}
  - {between: [fan.m3, ground], k: [1.5e5, 1.5e5, 4.0e5], c: [120, 120, 320]}
  - {between: [fan.m4, ground], k: [1.5e5, 1.5e5, 4.0e5], c: [120, 120, 320]}

analyses:
  - {type: modal, modes: 6}
  - type: campbell
    speed_hz: {from: 0, to: 60, points: 121}
    excitation_orders: [1, 2]
