# Uneven ground the footstep plan does not know, walked with and without the landing compliance
# (controller.config.sole_compliance, runner/sole_compliance.hpp: a landing sole turns about its
# centre of pressure onto the rim it rests on, then follows its measured tilt, until the other
# foot lifts off), for each pattern generator x position stabilizer. Each cell is the largest
# landing error (walking.max_landing_error); ✓: survived, every footprint within 1 cm of the
# plan and the final CoM within 2 cm (issue 12's flat-ground goals).
#  - ramp_5deg_*_level_soles: the 5 degree ramps with plans whose soles are level (the incline's
#    heights without its slope; planners/plans/ramp_*_level.yaml);
#  - rough_edge_*: the +-1 cm tiles of biped_rough.yaml with the grid moved so that a tile edge
#    lies under every footprint, at the given distance from the sole centre along x (sole
#    length 0.19 m; negative: behind the centre), from a level start (rough_flat_start).
#
#   walk-sim compare sim/scenarios/experiments/biped_walk_uneven.experiments.yaml --out results/walk_uneven
seeds: [1]
strategies:
  - name: preview-zmp_admittance
    set: {controller.config.generator: preview}
  - name: preview-zmp_admittance-stiff
    set: {controller.config.generator: preview, controller.config.sole_compliance.enabled: false}
  - name: dcm-zmp_admittance
    set: {controller.config.generator: dcm}
  - name: dcm-zmp_admittance-stiff
    set: {controller.config.generator: dcm, controller.config.sole_compliance.enabled: false}
  - name: preview-dcm_feedback
    set: {controller.config.generator: preview, controller.config.stabilizer: {type: dcm_feedback}}
  - name: preview-dcm_feedback-stiff
    set: {controller.config.generator: preview, controller.config.stabilizer: {type: dcm_feedback}, controller.config.sole_compliance.enabled: false}
  - name: dcm-dcm_feedback
    set: {controller.config.generator: dcm, controller.config.stabilizer: {type: dcm_feedback}}
  - name: dcm-dcm_feedback-stiff
    set: {controller.config.generator: dcm, controller.config.stabilizer: {type: dcm_feedback}, controller.config.sole_compliance.enabled: false}
experiments:
  - name: ramp_5deg_up_level_soles
    scenario: ../biped_ramp_up.yaml
    set: {log.rate: 10, controller.config.plan: planners/plans/ramp_up_level.yaml}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: ramp_5deg_down_level_soles
    scenario: ../biped_ramp_down.yaml
    set: {log.rate: 10, controller.config.plan: planners/plans/ramp_down_level.yaml}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: rough_edge_8cm_ahead
    scenario: ../biped_rough.yaml
    set: {log.rate: 10, terrain.rough_offset: [0.08, 0]}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: rough_edge_4cm_ahead
    scenario: ../biped_rough.yaml
    set: {log.rate: 10, terrain.rough_offset: [0.04, 0]}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: rough_edge_at_centre
    scenario: ../biped_rough.yaml
    set: {log.rate: 10, terrain.rough_offset: [0.0, 0]}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: rough_edge_4cm_behind
    scenario: ../biped_rough.yaml
    set: {log.rate: 10, terrain.rough_offset: [0.16, 0]}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
  - name: rough_edge_8cm_behind
    scenario: ../biped_rough.yaml
    set: {log.rate: 10, terrain.rough_offset: [0.12, 0]}
    metric: walking.max_landing_error
    pass: {survived: true, walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}
