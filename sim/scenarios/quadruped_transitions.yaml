# The quadruped under `quadruped_mpc` changing gait at the cycle boundaries: stand, trot at
# 0.5 m/s, walk at 0.3 m/s, stand, walk, trot (issue 13's transitions). Each segment's velocity
# tracking is in the summary's quadruped.segments.
name: quadruped_transitions
duration: 10.0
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
  type: quadruped_mpc
  rate: 1000
  config:
    commands:
      - {time: 0.0, gait: stand}
      - {time: 0.5, gait: trot, velocity: [0.5, 0.0]}
      - {time: 2.5, gait: walk, velocity: [0.3, 0.0]}
      - {time: 4.5, gait: stand, velocity: [0.0, 0.0]}
      - {time: 6.0, gait: walk, velocity: [0.3, 0.0]}
      - {time: 8.0, gait: trot, velocity: [0.5, 0.0]}
log:
  rate: 200
