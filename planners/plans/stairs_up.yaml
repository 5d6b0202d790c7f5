# Four stairs of 5 cm up (sim/scenarios/biped_stairs.yaml: stair_rise 0.05, stair_run 0.3,
# first riser 0.15 m ahead of the initial feet), climbed step-to: each foot in turn steps 0.3 m
# forward and 5 cm up onto the next tread, the other joins it, 8 steps; the last pair lands on
# the top landing, 0.2 m up. Sole heights are the optional per-step `z` above the initial feet
# (planners/include/walk/planners/footstep_plan.hpp); the plan, not the simulator's terrain,
# tells the controller where the treads are.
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
  - {foot: right, position: [0.3, -0.1], yaw: 0.0, z: 0.05}
  - {foot: left, position: [0.3, 0.1], yaw: 0.0, z: 0.05}
  - {foot: right, position: [0.6, -0.1], yaw: 0.0, z: 0.10}
  - {foot: left, position: [0.6, 0.1], yaw: 0.0, z: 0.10}
  - {foot: right, position: [0.9, -0.1], yaw: 0.0, z: 0.15}
  - {foot: left, position: [0.9, 0.1], yaw: 0.0, z: 0.15}
  - {foot: right, position: [1.2, -0.1], yaw: 0.0, z: 0.20}
  - {foot: left, position: [1.2, 0.1], yaw: 0.0, z: 0.20}
