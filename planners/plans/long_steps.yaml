# 8 steps forward of 0.3 m in 0.8 s each (0.6 s single, 0.2 s double support).
#   walk-pattern planners/plans/long_steps.yaml
com_height: 0.8
gravity: 9.81
sample_period: 0.005
preview_horizon: 1.6
weights:
  qe: 1.0
  qx: [0.0, 0.0, 0.0]
  r: 1.0e-06
timing:
  single_support: 0.6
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
  - foot: right
    position: [0.3, -0.1]
    yaw: 0.0
  - foot: left
    position: [0.6, 0.1]
    yaw: 0.0
  - foot: right
    position: [0.9, -0.1]
    yaw: 0.0
  - foot: left
    position: [1.2, 0.1]
    yaw: 0.0
  - foot: right
    position: [1.5, -0.1]
    yaw: 0.0
  - foot: left
    position: [1.8, 0.1]
    yaw: 0.0
  - foot: right
    position: [2.1, -0.1]
    yaw: 0.0
  - foot: left
    position: [2.4, 0.1]
    yaw: 0.0
