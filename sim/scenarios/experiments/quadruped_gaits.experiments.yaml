# The gait x speed table of issue 13: the torque-controlled quadruped under `quadruped_mpc`
# (sim/scenarios/quadruped_trot.yaml: stand 0.5 s, then the gait at the commanded motion), one
# column per gait of MIT's gait table. Every figure is from the simulator's ground truth (the
# summary's `quadruped` section, runner/quadruped_score.hpp): velocity errors are relative,
# |mean true velocity - command| / max(|command|, 0.1 m/s), over each command segment after its
# first second. A cell passes when the run survives and tracks its command within 10 %.
#
#   walk-sim compare sim/scenarios/experiments/quadruped_gaits.experiments.yaml --out results/gaits
seeds: [1]
strategies:
  - name: trot
    set: {"controller.config.commands[1].gait": trot}
  - name: walk
    set: {"controller.config.commands[1].gait": walk}
  - name: pace
    set: {"controller.config.commands[1].gait": pace}
  - name: bound
    set: {"controller.config.commands[1].gait": bound}
  - name: pronk
    set: {"controller.config.commands[1].gait": pronk}
  - name: gallop
    set: {"controller.config.commands[1].gait": gallop}
experiments:
  - name: forward_0_5_velocity_error
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20, "controller.config.commands[1].velocity": [0.5, 0]}
    metric: quadruped.max_velocity_error
    pass: {survived: true, quadruped.max_velocity_error: {max: 0.1}}
  - name: forward_1_0_velocity_error
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20, "controller.config.commands[1].velocity": [1.0, 0]}
    metric: quadruped.max_velocity_error
    pass: {survived: true, quadruped.max_velocity_error: {max: 0.1}}
  - name: forward_1_5_velocity_error
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20, "controller.config.commands[1].velocity": [1.5, 0]}
    metric: quadruped.max_velocity_error
    pass: {survived: true, quadruped.max_velocity_error: {max: 0.1}}
  - name: sideways_0_3_velocity_error
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20, "controller.config.commands[1].velocity": [0, 0.3]}
    metric: quadruped.max_velocity_error
    pass: {survived: true, quadruped.max_velocity_error: {max: 0.1}}
  - name: turning_1rad_s_yaw_rate_error
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20, "controller.config.commands[1].yaw_rate": 1.0}
    metric: quadruped.max_yaw_rate_error
    pass: {survived: true, quadruped.max_yaw_rate_error: {max: 0.1}}
  - name: fastest_forward
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20}
    search: {key: "controller.config.commands[1].velocity[0]", low: 0.2, high: 4.0,
             tolerance: 0.1, survive: {quadruped.max_velocity_error: {max: 0.1}}}
    unit: m/s
  - name: forward_1_0_max_tilt
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20, "controller.config.commands[1].velocity": [1.0, 0]}
    metric: quadruped.max_tilt
  - name: forward_1_0_height_error_rms
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20, "controller.config.commands[1].velocity": [1.0, 0]}
    metric: quadruped.height_error_rms
  - name: forward_1_0_mean_slip
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20, "controller.config.commands[1].velocity": [1.0, 0]}
    metric: quadruped.mean_slip
  - name: forward_1_0_cost_of_transport
    scenario: ../quadruped_trot.yaml
    set: {duration: 4, log.rate: 20, "controller.config.commands[1].velocity": [1.0, 0]}
    metric: quadruped.cost_of_transport
