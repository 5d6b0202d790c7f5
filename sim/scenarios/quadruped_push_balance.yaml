# The quadruped standing under `quadruped_balance` pushed sideways at the base: 40 N for 0.1 s
# (an impulse of 4 N s, a CoM velocity jump of about 0.44 m/s for its 9 kg) after one second of
# standing. Forward instead: --set "disturbances[0].direction=[1, 0, 0]".
# The largest 0.1 s push survived (walk-sim compare bisection to 2 N, seed 1), beside the LIPM
# capturability bound M omega d: left and right 6.56 N s (bound 5.94), forward 13.3 N s (10.8),
# backward 11.1 N s (9.54). Beyond it the CoP is at the support edge, the outer feet at f_min,
# and the body rolls (or pitches) over its feet: it has no step to take.
name: quadruped_push_balance
duration: 3.0
seed: 1
robot:
  urdf: models/robots/quadruped.urdf
  base: floating
  posture: nominal
  feet: [FR_foot, FL_foot, HR_foot, HL_foot]
  actuation: torque
world:
  time_step: 0.001
  method: dantzig
  contact: {stiffness: 5.0e5, damping: 2.0e3, friction: 0.8, max_contacts: 4}
terrain:
  type: plane
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: quadruped_balance
  rate: 1000
  config:
    commands:
      - {time: 0.0}
disturbances:
  - {type: push, link: body, point: [0, 0, 0], direction: [0, 1, 0], magnitude: 40,
     start: 1.0, duration: 0.1}
log:
  rate: 1000
