# The walking speed table of issue 12: for each pattern generator x stabilizer of the `walking`
# controller, the shortest step time (as the largest cadence, steps per second) that still walks
# 10 straight steps of 0.2 m, and the longest step that still walks 10 steps at one step per
# second (double support 20 % of each step). Bisection; a probe walks when it survives (completes,
# does not fall, nothing but the soles touches the ground) and meets issue 12's flat-ground
# goals, scored from the ground truth in the summary's `walking` fields: every footprint within
# 1 cm of the plan and the final CoM within 2 cm of the final feet's midpoint. The `-stiff`
# columns have the landing compliance off (controller.config.sole_compliance, on by default):
# on flat ground it costs some speed (it turns a landing sole whose CoP reaches the rim, as at
# a short double support's heel strike), on uneven ground it is what walks
# (biped_walk_uneven.experiments.yaml).
#
#   walk-sim compare sim/scenarios/experiments/biped_walk_speed.experiments.yaml --out results/speed
seeds: [1]
strategies:
  - name: preview-zmp_admittance
    set: {controller: {type: walking, rate: 1000, config: {generator: preview, stabilizer: {type: zmp_admittance}, straight: {steps: 10, step_length: 0.2, cadence: 1.0}}}}
  - name: preview-zmp_admittance-stiff
    set: {controller: {type: walking, rate: 1000, config: {generator: preview, stabilizer: {type: zmp_admittance}, straight: {steps: 10, step_length: 0.2, cadence: 1.0}, sole_compliance: {enabled: false}}}}
  - name: dcm-zmp_admittance
    set: {controller: {type: walking, rate: 1000, config: {generator: dcm, stabilizer: {type: zmp_admittance}, straight: {steps: 10, step_length: 0.2, cadence: 1.0}}}}
  - name: dcm-zmp_admittance-stiff
    set: {controller: {type: walking, rate: 1000, config: {generator: dcm, stabilizer: {type: zmp_admittance}, straight: {steps: 10, step_length: 0.2, cadence: 1.0}, sole_compliance: {enabled: false}}}}
  - name: preview-dcm_feedback
    set: {controller: {type: walking, rate: 1000, config: {generator: preview, stabilizer: {type: dcm_feedback}, straight: {steps: 10, step_length: 0.2, cadence: 1.0}}}}
  - name: preview-dcm_feedback-stiff
    set: {controller: {type: walking, rate: 1000, config: {generator: preview, stabilizer: {type: dcm_feedback}, straight: {steps: 10, step_length: 0.2, cadence: 1.0}, sole_compliance: {enabled: false}}}}
  - name: dcm-dcm_feedback
    set: {controller: {type: walking, rate: 1000, config: {generator: dcm, stabilizer: {type: dcm_feedback}, straight: {steps: 10, step_length: 0.2, cadence: 1.0}}}}
  - name: dcm-dcm_feedback-stiff
    set: {controller: {type: walking, rate: 1000, config: {generator: dcm, stabilizer: {type: dcm_feedback}, straight: {steps: 10, step_length: 0.2, cadence: 1.0}, sole_compliance: {enabled: false}}}}
experiments:
  - name: largest_cadence_20cm_steps
    scenario: ../biped_walk.yaml
    set: {duration: 16.5, log.rate: 10}
    search: {key: controller.config.straight.cadence, low: 0.8, high: 4.0, tolerance: 0.05,
             survive: {walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}}
  - name: longest_step_at_1_step_per_s
    scenario: ../biped_walk.yaml
    set: {duration: 14, log.rate: 10}
    search: {key: controller.config.straight.step_length, low: 0.05, high: 0.6, tolerance: 0.01,
             survive: {walking.max_landing_error: {max: 0.01}, walking.final_com_error: {max: 0.02}}}
