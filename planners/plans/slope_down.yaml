# A 5 degree slope down, approximated as in slope_up.yaml: 8 alternating steps of 0.25 m from
# the top landing of sim/scenarios/biped_slope.yaml, each landing on its own tread
# 0.021881 m lower than the previous footprint (sim/scenarios/biped_slope_down.yaml).
com_height: 0.8
gravity: 9.81
sample_period: 0.005
preview_horizon: 1.6
weights:
  qe: 1.0
  qx: [0.0, 0.0, 0.0]
  r: 1.0e-06
timing:
  single_support: 0.8
  double_support: 0.2
  initial_double_support: 1.6
  final_double_support: 2.0
swing_height: 0.05
sole:
  length: 0.22
  width: 0.12
initial_feet:
  right:
    position: [0.0, -0.1]
    yaw: 0.0
  left:
    position: [0.0, 0.1]
    yaw: 0.0
steps:
  - {foot: right, position: [0.25, -0.1], yaw: 0.0, z: -0.021881}
  - {foot: left, position: [0.50, 0.1], yaw: 0.0, z: -0.043761}
  - {foot: right, position: [0.75, -0.1], yaw: 0.0, z: -0.065642}
  - {foot: left, position: [1.00, 0.1], yaw: 0.0, z: -0.087522}
  - {foot: right, position: [1.25, -0.1], yaw: 0.0, z: -0.109403}
  - {foot: left, position: [1.50, 0.1], yaw: 0.0, z: -0.131284}
  - {foot: right, position: [1.75, -0.1], yaw: 0.0, z: -0.153164}
  - {foot: left, position: [2.00, 0.1], yaw: 0.0, z: -0.175045}
