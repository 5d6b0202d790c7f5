# The biped walking down a true 5 degree slope under the `walking` controller: walk-sim's `ramp`
# terrain (flat up to x = 0.375 m, then an incline of -0.0873 rad over 2 m, flat beyond), walked
# from the footstep plan planners/plans/ramp_down.yaml: 9 steps of 0.25 m, each sole at the
# incline's height under its centre (z) and pitched with it (pitch); the controller never sees
# the terrain. The stepped approximation of the same slope: biped_slope_down.yaml.
# Other stabilizer: --set "controller.config.stabilizer={type: dcm_feedback}".
name: biped_ramp_down
duration: 12.8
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
  type: ramp
  ramp_start: 0.375
  ramp_length: 2.0
  ramp_angle: -0.0873
  ramp_width: 2.0
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: walking
  rate: 1000
  config:
    plan: planners/plans/ramp_down.yaml
    generator: preview
    stabilizer: {type: zmp_admittance, k_x: 8.0, k_p: 1.5, max_com_offset: 0.1}
log:
  rate: 200
