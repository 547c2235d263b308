# A cantilevered deck with a hatch, meshed by Gmsh (cases/meshes/platform.geo -> platform.msh):
# 6 m x 3 m, 1.0 m x 0.8 m hatch, 50 mm steel plate (shell elements; an assumed thickness:
# the mesh has no beams, so the plate alone carries the cantilever),
# clamped at the wall x = 0, with the study's 65 kg pump on four rubber mounts at the
# mesh's named points. Axes: x along the cantilever, y across, z up; SI units.
title: Gmsh-meshed cantilevered deck with the pump

materials:
  steel: {E: 210e9, nu: 0.3, rho: 7850}

shell_sections:
  plate50: {thickness: 0.050, material: steel}

meshes:
  deck:
    file: meshes/platform.msh
    shells: [{group: deck, section: plate50}]

nodes:
  # an alias for the mesh node at the middle of the tip edge
  tip: {nearest: [6, 0, 0], max_distance: 0.2}

node_sets:
  wall: {plane: {point: [0, 0, 0], normal: [1, 0, 0], tolerance: 1e-6}}

supports:
  - {nodes: [wall], fix: all}

bodies:
  pump:
    mass: 65
    cg: [1.5, 0.0, 0.4]
    inertia: [2.32, 2.32, 0.73]
    points:
      m1: [1.2, -0.4, 0.05]
      m2: [1.8, -0.4, 0.05]
      m3: [1.8, 0.4, 0.05]
      m4: [1.2, 0.4, 0.05]

mounts:
  - {between: [pump.m1, deck.pump_mount_1], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m2, deck.pump_mount_2], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m3, deck.pump_mount_3], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}
  - {between: [pump.m4, deck.pump_mount_4], k: [1.0e5, 2.375e5, 2.375e5], c: [89, 181.25, 169.25]}

loads:
  # 2 kPa downward on the whole deck (the deck's normals point +z).
  crowd:
    - {type: pressure, on: deck, pressure: -2000}

analyses:
  - {type: modal, modes: 10}
  - {type: static, name: dead_weight, gravity: [0, 0, -9.81],
     outputs: [{at: tip, directions: [z]}]}
  - {type: static, name: crowd, loads: [crowd], outputs: [{at: tip, directions: [z]}]}
