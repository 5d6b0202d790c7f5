# The built-in default footstep plan of walk-pattern (walk::defaultFootstepPlan()):
# 10 steps forward of 0.2 m, right foot first, feet 0.2 m apart, single support 0.8 s,
# double support 0.2 s, CoM height 0.8 m, T = 5 ms, 1.6 s preview.
# Format: planners/include/walk/planners/footstep_plan.hpp. Every key is required.
#   walk-pattern planners/plans/default.yaml --out pattern.csv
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
  - foot: right
    position: [0.2, -0.1]
    yaw: 0.0
  - foot: left
    position: [0.4, 0.1]
    yaw: 0.0
  - foot: right
    position: [0.6000000000000001, -0.1]
    yaw: 0.0
  - foot: left
    position: [0.8, 0.1]
    yaw: 0.0
  - foot: right
    position: [1.0, -0.1]
    yaw: 0.0
  - foot: left
    position: [1.2000000000000002, 0.1]
    yaw: 0.0
  - foot: right
    position: [1.4000000000000001, -0.1]
    yaw: 0.0
  - foot: left
    position: [1.6, 0.1]
    yaw: 0.0
  - foot: right
    position: [1.8, -0.1]
    yaw: 0.0
  - foot: left
    position: [2.0, 0.1]
    yaw: 0.0
