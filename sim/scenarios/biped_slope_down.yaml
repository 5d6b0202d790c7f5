# The biped walking down the 5 degree slope of biped_slope.yaml (stairs of one 0.25 m tread per
# footprint, 21.9 mm rise) under the `walking` controller, from planners/plans/slope_down.yaml:
# it starts on the top landing facing -x, 8 alternating steps of 0.25 m down to the ground.
# The true slope, walked with pitched soles from flat ground: biped_ramp_down.yaml.
name: biped_slope_down
duration: 12.5
seed: 1
robot:
  urdf: models/robots/biped.urdf
  base: floating
  posture: nominal
  feet: [r_sole, l_sole]
  actuation: servo
  # On the top landing (8 x 21.9 mm up, 0.125 m beyond the last riser), facing down (-x);
  # 0.9289 m: the nominal base height of the shipped biped.
  base_position: [2.0, 0.0, 1.10395]
  base_rpy: [0.0, 0.0, 3.141592653589793]
world:
  time_step: 0.001
  method: dantzig
terrain:
  # 5 degrees as stairs: one 0.25 m tread per footprint, rise 0.25 tan(0.0873) m.
  type: stairs
  stair_start: 0.125
  stair_rise: 0.021881
  stair_run: 0.25
  stair_count: 8
  stair_landing: 1.0
  stair_width: 2.0
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: walking
  rate: 1000
  config:
    plan: planners/plans/slope_down.yaml
    generator: preview
    stabilizer: {type: zmp_admittance, k_x: 8.0, k_p: 1.5, max_com_offset: 0.1}
log:
  rate: 200
