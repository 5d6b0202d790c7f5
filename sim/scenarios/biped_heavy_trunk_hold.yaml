# Model error: the simulated biped's pelvis (its trunk) is 1.2 times as heavy as the URDF says
# (mass and rotational inertia; +1.4 kg), standing under `hold`. The controller loads the URDF
# unchanged, so its model is 1.4 kg (3.4 %) light.
name: biped_heavy_trunk_hold
duration: 3.0
seed: 1
robot:
  urdf: models/robots/biped.urdf
  base: floating
  posture: nominal
  feet: [r_sole, l_sole]
  actuation: servo
  mass_scale: {pelvis: 1.2}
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
log:
  rate: 1000
