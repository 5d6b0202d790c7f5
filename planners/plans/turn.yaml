# Walking along a left arc: 8 steps of about 0.15 m, turning 15 degrees per step.
# Format: planners/include/walk/planners/footstep_plan.hpp.
#   walk-pattern planners/plans/turn.yaml --out turn.csv
com_height: 0.8
gravity: 9.81
sample_period: 0.005
preview_horizon: 1.6
weights: {qe: 1.0, qx: [0.0, 0.0, 0.0], r: 1.0e-6}
timing:
  single_support: 0.8
  double_support: 0.2
  initial_double_support: 1.6
  final_double_support: 2.0
swing_height: 0.05
sole: {length: 0.22, width: 0.12}
initial_feet:
  right: {position: [0.0, -0.1], yaw: 0.0}
  left: {position: [0.0, 0.1], yaw: 0.0}
steps:
  - {foot: right, position: [0.1742, -0.0771], yaw: 0.261799}
  - {foot: left, position: [0.2365, 0.1634], yaw: 0.523599}
  - {foot: right, position: [0.4759, 0.0971], yaw: 0.785398}
  - {foot: left, position: [0.4096, 0.3365], yaw: 1.047198}
  - {foot: right, position: [0.6500, 0.3988], yaw: 1.308997}
  - {foot: left, position: [0.4730, 0.5730], yaw: 1.570796}
  - {foot: right, position: [0.6500, 0.7471], yaw: 1.832596}
  - {foot: left, position: [0.4096, 0.8094], yaw: 2.094395}
