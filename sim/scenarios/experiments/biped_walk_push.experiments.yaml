# Pushes while walking (issue 12): the default 10-step plan under the `walking` controller, a
# 0.1 s push at the pelvis at t = 4.0 s, the middle of the third step's single support (1.6 s
# initial double support, then 1 s per step: single support of step 3 from 3.6 s to 4.4 s, on
# the left foot while the right one swings). The largest survived push forward, backward, to
# the left (towards the stance foot) and to the right (towards the swing foot), by bisection,
# printed as an impulse. Columns: generator x stabilizer x step adaptation off (the footsteps
# stay as planned) or on (controller.config.step_adaptation, step_adaptation_layer.hpp: the
# landing moved from the estimated DCM, the references re-planned from the estimated state).
#
#   walk-sim compare sim/scenarios/experiments/biped_walk_push.experiments.yaml --out results/walk_push
seeds: [1]
strategies:
  - name: preview-zmp_admittance
    set: {controller.config.generator: preview}
  - name: preview-zmp_admittance-adapt
    set: {controller.config.generator: preview, controller.config.step_adaptation: {enabled: true}}
  - name: dcm-zmp_admittance
    set: {controller.config.generator: dcm}
  - name: dcm-zmp_admittance-adapt
    set: {controller.config.generator: dcm, controller.config.step_adaptation: {enabled: true}}
  - name: preview-dcm_feedback
    set: {controller.config.generator: preview, controller.config.stabilizer: {type: dcm_feedback}}
  - name: preview-dcm_feedback-adapt
    set: {controller.config.generator: preview, controller.config.stabilizer: {type: dcm_feedback}, controller.config.step_adaptation: {enabled: true}}
  - name: dcm-dcm_feedback
    set: {controller.config.generator: dcm, controller.config.stabilizer: {type: dcm_feedback}}
  - name: dcm-dcm_feedback-adapt
    set: {controller.config.generator: dcm, controller.config.stabilizer: {type: dcm_feedback}, controller.config.step_adaptation: {enabled: true}}
experiments:
  - name: push_forward
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, disturbances: [{type: push, link: pelvis, point: [0, 0, 0], direction: [1, 0, 0], magnitude: 0, start: 4.0, duration: 0.1}]}
    search: {key: 'disturbances[0].magnitude', low: 0, high: 400, tolerance: 5, report: impulse}
  - name: push_backward
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, disturbances: [{type: push, link: pelvis, point: [0, 0, 0], direction: [-1, 0, 0], magnitude: 0, start: 4.0, duration: 0.1}]}
    search: {key: 'disturbances[0].magnitude', low: 0, high: 400, tolerance: 5, report: impulse}
  - name: push_left_to_stance_foot
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, disturbances: [{type: push, link: pelvis, point: [0, 0, 0], direction: [0, 1, 0], magnitude: 0, start: 4.0, duration: 0.1}]}
    search: {key: 'disturbances[0].magnitude', low: 0, high: 400, tolerance: 5, report: impulse}
  - name: push_right_to_swing_foot
    scenario: ../biped_walk.yaml
    set: {log.rate: 10, disturbances: [{type: push, link: pelvis, point: [0, 0, 0], direction: [0, -1, 0], magnitude: 0, start: 4.0, duration: 0.1}]}
    search: {key: 'disturbances[0].magnitude', low: 0, high: 400, tolerance: 5, report: impulse}
