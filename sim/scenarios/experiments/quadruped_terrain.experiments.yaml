# Issue 13's transitions, pushes, slopes and rough ground for the quadruped under
# `quadruped_mpc` (trot unless the scenario says otherwise), with and without slope adaptation
# (the body's roll and pitch references following the ground plane fitted through the feet).
# Figures from the simulator's ground truth (the summary's `quadruped` section); velocity errors
# are relative to the command (runner/quadruped_score.hpp); pushes at the body for 0.1 s while
# trotting at 0.5 m/s, the largest survived found by bisection and printed as an impulse.
#
#   walk-sim compare sim/scenarios/experiments/quadruped_terrain.experiments.yaml --out results/terrain
seeds: [1]
strategies:
  - name: slope_adaptation
    set: {controller.config.slope_adaptation: true}
  - name: level_body
    set: {controller.config.slope_adaptation: false}
experiments:
  - name: transitions_velocity_error
    scenario: ../quadruped_transitions.yaml
    set: {log.rate: 20}
    metric: quadruped.max_velocity_error
    pass: {survived: true, quadruped.max_velocity_error: {max: 0.1}}
  - name: push_lateral
    scenario: ../quadruped_trot_push.yaml
    set: {log.rate: 20}
    search: {key: "disturbances[0].magnitude", low: 0, high: 600, tolerance: 5, report: impulse}
  - name: push_forward
    scenario: ../quadruped_trot_push.yaml
    set: {log.rate: 20, "disturbances[0].direction": [1, 0, 0]}
    search: {key: "disturbances[0].magnitude", low: 0, high: 600, tolerance: 5, report: impulse}
  - name: slope_15deg_up_velocity_error
    scenario: ../quadruped_slope.yaml
    set: {log.rate: 20}
    metric: quadruped.max_velocity_error
    pass: {survived: true, quadruped.max_velocity_error: {max: 0.1}}
  - name: slope_15deg_up_max_tilt
    scenario: ../quadruped_slope.yaml
    set: {log.rate: 20}
    metric: quadruped.max_tilt
  - name: slope_15deg_down_velocity_error
    scenario: ../quadruped_slope.yaml
    set: {log.rate: 20, terrain.tilt_angle: 0.2618}
    metric: quadruped.max_velocity_error
    pass: {survived: true, quadruped.max_velocity_error: {max: 0.1}}
  - name: slope_15deg_down_max_tilt
    scenario: ../quadruped_slope.yaml
    set: {log.rate: 20, terrain.tilt_angle: 0.2618}
    metric: quadruped.max_tilt
  - name: rough_2cm_0_5_velocity_error
    scenario: ../quadruped_rough.yaml
    set: {log.rate: 20}
    metric: quadruped.max_velocity_error
    pass: {survived: true, quadruped.max_velocity_error: {max: 0.1}}
  - name: rough_2cm_1_0_velocity_error
    scenario: ../quadruped_rough.yaml
    set: {log.rate: 20, "controller.config.commands[1].velocity": [1.0, 0]}
    metric: quadruped.max_velocity_error
    pass: {survived: true, quadruped.max_velocity_error: {max: 0.1}}
