# 8 steps to the left: the left foot steps 0.1 m out, the right foot follows, four times
# (0.4 m in all), the default timing.
#   walk-pattern planners/plans/sideways.yaml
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
  - foot: left
    position: [0, 0.2]
    yaw: 0.0
  - foot: right
    position: [0, 0]
    yaw: 0.0
  - foot: left
    position: [0, 0.3]
    yaw: 0.0
  - foot: right
    position: [0, 0.1]
    yaw: 0.0
  - foot: left
    position: [0, 0.4]
    yaw: 0.0
  - foot: right
    position: [0, 0.2]
    yaw: 0.0
  - foot: left
    position: [0, 0.5]
    yaw: 0.0
  - foot: right
    position: [0, 0.3]
    yaw: 0.0
