# The biped walking up a 5 degree slope under the `walking` controller, from the footstep plan
# planners/plans/slope_up.yaml (per-step sole heights; the controller never sees the terrain).
# walk-sim's `slope` terrain passes through the origin, under the robot's initial soles, and
# the plan carries no sole pitch, so the slope is approximated by stairs: one 0.25 m tread per
# footprint rising 0.25 tan(0.0873) = 21.9 mm, the mean gradient 5 degrees; 8 alternating steps
# of 0.25 m, the feet landing level. Down: biped_slope_down.yaml.
# The true slope, walked with pitched soles from flat ground: biped_ramp_up.yaml.
name: biped_slope
duration: 12.5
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
    plan: planners/plans/slope_up.yaml
    generator: preview
    stabilizer: {type: zmp_admittance, k_x: 8.0, k_p: 1.5, max_com_offset: 0.1}
log:
  rate: 200
