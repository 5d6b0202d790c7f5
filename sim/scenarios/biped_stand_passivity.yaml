# The torque-controlled biped balancing on flat ground under the `torque_balance` controller:
# the state observer (estimator from the IMU, encoders and sole force/torque sensors), the
# passivity stabilizer (CoM and trunk spring-dampers, the contact-force QP over the sole
# corners) and joint torques tau = g_q - sum J^T w plus light joint damping. After one second
# the push of biped_stand_balance.yaml: 60 N for 0.1 s at the pelvis.
name: biped_stand_passivity
duration: 3.0
seed: 1
robot:
  urdf: models/robots/biped.urdf
  base: floating
  posture: nominal
  feet: [r_sole, l_sole]
  actuation: torque
world:
  time_step: 0.001
  method: dantzig
terrain:
  type: plane
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: torque_balance
  rate: 1000
disturbances:
  - {type: push, link: pelvis, point: [0, 0, 0], direction: [1, 0, 0], magnitude: 60,
     start: 1.0, duration: 0.1}
log:
  rate: 1000
