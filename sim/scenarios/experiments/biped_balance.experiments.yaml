# The balance-strategy comparison of issue 11 (seed 001's experiments) on the shipped biped:
# every experiment with every strategy, position-controlled (the `balance` controller with
# zmp_admittance, dcm_feedback or hip_strategy; servo joints) and torque-controlled
# (`torque_balance` with the passivity stabilizer; torque joints). A run survives when it
# completes, does not fall and nothing but the soles touches the ground.
#
#   walk-sim compare sim/scenarios/experiments/biped_balance.experiments.yaml --out results/balance
#
# Rows: quiet standing (10 s: CoM drift, trunk tilt, joint-torque rms); the largest 0.1 s pelvis
# push survived forward, backward and to the left (bisection to 5 N, printed as an impulse beside
# the LIPM capturability bound M omega d); a steady 20 N and 40 N push on the pelvis for 3 s
# (CoM offset while held, time to settle after the release; 40 N at the pelvis, 0.93 m up, asks
# for a ZMP f h / (M g) = 9.2 cm ahead of the CoM's ground point before any CoM motion, 3 mm
# from the toe of this 41 kg biped: no strategy here holds it); both soles on platforms moving +-2 mm at 1 to
# 8 Hz, in and out of phase (5 s, the largest trunk tilt and CoM displacement, pass =
# survived); the floor tilting
# by 5 degrees in pitch over 4 s; a near-singular stance (knees at 0.1 rad, 5.7 degrees from
# straight) pushed by 60 N; the trunk (pelvis) 20 % heavier than the controller's model, pushed
# by 60 N.
seeds: [1, 2]
strategies:
  - name: zmp_admittance
    set: {robot.actuation: servo, controller: {type: balance, rate: 1000, config: {stabilizer: {type: zmp_admittance}}}}
  - name: dcm_feedback
    set: {robot.actuation: servo, controller: {type: balance, rate: 1000, config: {stabilizer: {type: dcm_feedback}}}}
  - name: hip_strategy
    set: {robot.actuation: servo, controller: {type: balance, rate: 1000, config: {stabilizer: {type: hip_strategy}}}}
  - name: passivity
    set: {robot.actuation: torque, controller: {type: torque_balance, rate: 1000}}
experiments:
  - name: quiet_standing_com_drift
    scenario: ../biped_stand_balance.yaml
    set: {duration: 10, disturbances: []}
    metric: final_com_displacement
  - name: quiet_standing_tilt
    scenario: ../biped_stand_balance.yaml
    set: {duration: 10, disturbances: []}
    metric: max_base_tilt
  - name: quiet_standing_torque_rms
    scenario: ../biped_stand_balance.yaml
    set: {duration: 10, disturbances: []}
    metric: torque_rms
  - name: push_forward
    scenario: ../biped_stand_balance.yaml
    search: {key: 'disturbances[0].magnitude', low: 0, high: 400, tolerance: 5, report: impulse}
    bound: capturability
  - name: push_backward
    scenario: ../biped_stand_balance.yaml
    set:
      disturbances[0].direction: [-1, 0, 0]
    search: {key: 'disturbances[0].magnitude', low: 0, high: 400, tolerance: 5, report: impulse}
    bound: capturability
  - name: push_left
    scenario: ../biped_stand_balance.yaml
    set:
      disturbances[0].direction: [0, 1, 0]
    search: {key: 'disturbances[0].magnitude', low: 0, high: 400, tolerance: 5, report: impulse}
    bound: capturability
  - name: steady_20N_offset
    scenario: ../biped_stand_balance.yaml
    set: {duration: 7, disturbances: [{type: push, link: pelvis, point: [0, 0, 0], direction: [1, 0, 0], magnitude: 20, start: 1.0, duration: 3.0}]}
    metric: 'disturbances[0].com_offset_at_end'
  - name: steady_20N_settle_time
    scenario: ../biped_stand_balance.yaml
    set: {duration: 7, disturbances: [{type: push, link: pelvis, point: [0, 0, 0], direction: [1, 0, 0], magnitude: 20, start: 1.0, duration: 3.0}]}
    metric: 'disturbances[0].settle_time'
  - name: steady_40N_offset
    scenario: ../biped_stand_balance.yaml
    set: {duration: 7, disturbances: [{type: push, link: pelvis, point: [0, 0, 0], direction: [1, 0, 0], magnitude: 40, start: 1.0, duration: 3.0}]}
    metric: 'disturbances[0].com_offset_at_end'
  - name: steady_40N_settle_time
    scenario: ../biped_stand_balance.yaml
    set: {duration: 7, disturbances: [{type: push, link: pelvis, point: [0, 0, 0], direction: [1, 0, 0], magnitude: 40, start: 1.0, duration: 3.0}]}
    metric: 'disturbances[0].settle_time'
  - name: platforms_1Hz_in_phase
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 1, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 1, phase: 0}]}}
    metric: max_base_tilt
  - name: platforms_1Hz_in_phase_com
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 1, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 1, phase: 0}]}}
    metric: max_com_displacement
  - name: platforms_2Hz_in_phase
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 2, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 2, phase: 0}]}}
    metric: max_base_tilt
  - name: platforms_2Hz_in_phase_com
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 2, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 2, phase: 0}]}}
    metric: max_com_displacement
  - name: platforms_4Hz_in_phase
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 4, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 4, phase: 0}]}}
    metric: max_base_tilt
  - name: platforms_4Hz_in_phase_com
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 4, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 4, phase: 0}]}}
    metric: max_com_displacement
  - name: platforms_8Hz_in_phase
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 8, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 8, phase: 0}]}}
    metric: max_base_tilt
  - name: platforms_8Hz_in_phase_com
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 8, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 8, phase: 0}]}}
    metric: max_com_displacement
  - name: platforms_1Hz_out_of_phase
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 1, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 1, phase: 3.14159265358979}]}}
    metric: max_base_tilt
  - name: platforms_1Hz_out_of_phase_com
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 1, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 1, phase: 3.14159265358979}]}}
    metric: max_com_displacement
  - name: platforms_2Hz_out_of_phase
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 2, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 2, phase: 3.14159265358979}]}}
    metric: max_base_tilt
  - name: platforms_2Hz_out_of_phase_com
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 2, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 2, phase: 3.14159265358979}]}}
    metric: max_com_displacement
  - name: platforms_4Hz_out_of_phase
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 4, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 4, phase: 3.14159265358979}]}}
    metric: max_base_tilt
  - name: platforms_4Hz_out_of_phase_com
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 4, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 4, phase: 3.14159265358979}]}}
    metric: max_com_displacement
  - name: platforms_8Hz_out_of_phase
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 8, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 8, phase: 3.14159265358979}]}}
    metric: max_base_tilt
  - name: platforms_8Hz_out_of_phase_com
    scenario: ../biped_stand_balance.yaml
    set: {duration: 5, disturbances: [], terrain: {type: platforms, platforms: [{position: [0, -0.1], amplitude: 0.002, frequency: 8, phase: 0}, {position: [0, 0.1], amplitude: 0.002, frequency: 8, phase: 3.14159265358979}]}}
    metric: max_com_displacement
  - name: floor_tilting_5deg
    scenario: ../biped_stand_balance.yaml
    set: {duration: 7, disturbances: [], terrain: {type: tilting, tilt_axis: 1.5707963267949, tilt_angle: 0.0872664626, tilt_start: 1.0, tilt_duration: 4.0}}
    metric: max_com_displacement
  - name: near_singular_knees
    scenario: ../biped_stand_balance.yaml
    set: {robot.joints: {r_hip_pitch: -0.05, r_knee: 0.1, r_ankle_pitch: -0.05, l_hip_pitch: -0.05, l_knee: 0.1, l_ankle_pitch: -0.05}, robot.base_position: [0, 0, 0.999]}
    metric: max_com_displacement
  - name: trunk_20pc_heavier
    scenario: ../biped_stand_balance.yaml
    set: {robot.mass_scale: {pelvis: 1.2}}
    metric: max_com_displacement
