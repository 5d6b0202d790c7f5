# The walking experiments of issue 12: every shipped footstep plan and terrain under the
# `walking` controller, for each pattern generator x position stabilizer. Each cell is the
# largest landing error of the walk (walking.max_landing_error, from the ground truth against
# the plan anchored on the true initial soles, walking_score.hpp); a cell passes (✓) when the
# robot survived and meets issue 12's flat-ground goals: every footprint within 1 cm of the plan
# and the final CoM within 2 cm of the final feet's midpoint. On terrain the height errors are
# the terrain's: the plans are flat except where they give heights (stairs, slopes, ramps).
#
#   walk-sim compare sim/scenarios/experiments/biped_walk_plans.experiments.yaml --out results/walk_plans
seeds: [1]
strategies:
  - name: preview-zmp_admittance
    set: {controller.config.generator: preview}
  - name: dcm-zmp_admittance
    set: {controller.config.generator: dcm}
  - name: preview-dcm_feedback
    set: {controller.config.generator: preview, controller.config.stabilizer: {type: dcm_feedback}}
  - name: dcm-dcm_feedback
    set: {controller.config.generator: dcm, controller.config.stabilizer: {type: dcm_feedback}}
experiments:
  - name: default_10x0_2m
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, controller.config.plan: planners/plans/default.yaml, duration: 14.0}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: straight_20_steps
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, controller.config.plan: planners/plans/straight20.yaml, duration: 24.0}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: turning
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, controller.config.plan: planners/plans/turn.yaml, duration: 12.0}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: sideways
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, controller.config.plan: planners/plans/sideways.yaml, duration: 12.0}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: backward
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, controller.config.plan: planners/plans/backward.yaml, duration: 12.0}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: long_steps_0_3m_in_0_8s
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, controller.config.plan: planners/plans/long_steps.yaml, duration: 10.5}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: stairs_5cm_up
    scenario: ../biped_stairs.yaml
    set: {log.rate: 10}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: stairs_5cm_down
    scenario: ../biped_stairs_down.yaml
    set: {log.rate: 10}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: ramp_5deg_up
    scenario: ../biped_ramp_up.yaml
    set: {log.rate: 10}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: ramp_5deg_down
    scenario: ../biped_ramp_down.yaml
    set: {log.rate: 10}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: slope_5deg_as_steps_up
    scenario: ../biped_slope.yaml
    set: {log.rate: 10}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: slope_5deg_as_steps_down
    scenario: ../biped_slope_down.yaml
    set: {log.rate: 10}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: rough_1cm_seed_1
    scenario: ../biped_rough.yaml
    set: {log.rate: 10, terrain.rough_seed: 1}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: rough_1cm_seed_2
    scenario: ../biped_rough.yaml
    set: {log.rate: 10, terrain.rough_seed: 2}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: rough_1cm_seed_3
    scenario: ../biped_rough.yaml
    set: {log.rate: 10, terrain.rough_seed: 3}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
