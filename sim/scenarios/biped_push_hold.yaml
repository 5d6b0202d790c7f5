# The biped under `hold` pushed forward at the pelvis: 60 N for 0.1 s (an impulse of 6 N s,
# a CoM velocity jump of about 0.15 m/s) after one second of standing.
name: biped_push_hold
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
  type: hold
  rate: 1000
  config: {kp: 3000, kd: 300}
disturbances:
  - {type: push, link: pelvis, point: [0, 0, 0], direction: [1, 0, 0], magnitude: 60,
     start: 1.0, duration: 0.1}
log:
  rate: 1000
