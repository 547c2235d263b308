# Absorbers designed by the optimise analysis 'bars' of cases/study_rig/design.yaml.
# Objective (rms over 11 frequencies 46-48 Hz):
#   no absorber 1.39764e-06, start 1.04506e-06, design 8.98789e-07.
# Reduction of each output's RMS over those frequencies:
#   pump.top.x 33.7 %, pump.top.y 59.2 %, pump.top.z 49.1 %
#   pump.drive_end.x 26.0 %, pump.drive_end.y 33.4 %, pump.drive_end.z 28.8 %
#   pump.pump_end.x 26.0 %, pump.pump_end.y 34.3 %, pump.pump_end.z 67.7 %
# Written by `tmdfe run`. A case that includes it (include: [bars_designed.yaml]) builds
# these absorbers at the design; it must define the points and materials they name:
#   pump.back_high, pump.x_high, pump.y_high, steel
absorbers:
  bar_x:
    type: bar
    at: pump.y_high
    axis: [0, 1, 0]
    y_reference: [1, 0, 0]
    section: {b: 0.006, d: 0.006}
    length: 0.06638451104624797
    material: steel
    elements: 8
    tip: {cylinder: {diameter: 0.047, length: 0.05874153735763208, density: 7850}, axis: along, offset: 0}
  bar_y:
    type: bar
    at: pump.x_high
    axis: [1, 0, 0]
    y_reference: [0, 1, 0]
    section: {b: 0.006, d: 0.006}
    length: 0.0687057524354938
    material: steel
    elements: 8
    tip: {cylinder: {diameter: 0.047, length: 0.056684800967318615, density: 7850}, axis: along, offset: 0}
  bar_z:
    type: bar
    at: pump.back_high
    axis: [-1, 0, 0]
    y_reference: [0, 0, 1]
    section: {b: 0.006, d: 0.006}
    length: 0.06886703870406329
    material: steel
    elements: 8
    tip: {cylinder: {diameter: 0.047, length: 0.056561881947628186, density: 7850}, axis: along, offset: 0}
