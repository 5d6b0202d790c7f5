# The 5 degree ramp up of ramp_up.yaml with every sole level (pitch 0): a plan that knows the
# incline's heights but not its slope. Walked by the landing soles settling onto the incline
# (sole_compliance, runner/sole_compliance.hpp); with the compliance off the soles land on one
# rim and the walk fails (biped_walk_uneven.experiments.yaml).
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
  - {foot: right, position: [0.25, -0.1], yaw: 0.0}
  - {foot: left, position: [0.50, 0.1], yaw: 0.0, z: 0.010936, pitch: 0.0}
  - {foot: right, position: [0.75, -0.1], yaw: 0.0, z: 0.032808, pitch: 0.0}
  - {foot: left, position: [1.00, 0.1], yaw: 0.0, z: 0.054680, pitch: 0.0}
  - {foot: right, position: [1.25, -0.1], yaw: 0.0, z: 0.076553, pitch: 0.0}
  - {foot: left, position: [1.50, 0.1], yaw: 0.0, z: 0.098425, pitch: 0.0}
  - {foot: right, position: [1.75, -0.1], yaw: 0.0, z: 0.120297, pitch: 0.0}
  - {foot: left, position: [2.00, 0.1], yaw: 0.0, z: 0.142169, pitch: 0.0}
  - {foot: right, position: [2.25, -0.1], yaw: 0.0, z: 0.164041, pitch: 0.0}
