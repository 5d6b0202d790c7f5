# The quadruped trotting under `quadruped_mpc` (MIT Cheetah 3 architecture: two-stage
# estimation, gait scheduler, convex MPC every 0.03 s, leg control at 1 kHz): 0.5 s standing,
# then a trot accelerating to 0.5 m/s forward. Other speeds:
#   --set "controller.config.commands=[{time: 0, gait: stand}, {time: 0.5, gait: trot, velocity: [1.0, 0]}]"
name: quadruped_trot
duration: 4.0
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
log:
  rate: 200
