# The biped balancing on flat ground under the `balance` controller: the state observer
# (estimator from the IMU, encoders and sole force/torque sensors), the zmp_admittance
# stabilizer on the initial stance and whole-body IK to the joint servos. After one second a
# 60 N push of 0.1 s at the pelvis (the impulse of biped_push_hold.yaml); the stabilizer can be
# swapped with --set controller.config.stabilizer.type=dcm_feedback.
name: biped_stand_balance
duration: 3.0
seed: 1
robot:
  urdf: models/robots/biped.urdf
  base: floating
  posture: nominal
  feet: [r_sole, l_sole]
  actuation: servo
world:
  time_step: 0.001
  method: dantzig
terrain:
  type: plane
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: balance
  rate: 1000
  config:
    stabilizer: {type: zmp_admittance, k_x: 8.0, k_p: 1.5, max_com_offset: 0.1}
    servo: {kp: 3000, kd: 300}
disturbances:
  - {type: push, link: pelvis, point: [0, 0, 0], direction: [1, 0, 0], magnitude: 60,
     start: 1.0, duration: 0.1}
log:
  rate: 1000
