# The biped walking down the four stairs of 5 cm of biped_stairs.yaml under the `walking`
# controller, from the footstep plan planners/plans/stairs_down.yaml (per-step sole heights down
# to -0.2 m; the controller never sees the terrain): it starts on the top landing facing -x and
# steps down step-to, one tread of 0.3 m per pair of steps, to the ground.
# Fewer stairs: --set controller.config.steps=4 (two treads).
name: biped_stairs_down
duration: 12.5
seed: 1
robot:
  urdf: models/robots/biped.urdf
  base: floating
  posture: nominal
  feet: [r_sole, l_sole]
  actuation: servo
  # On the top landing (0.2 m up, 0.15 m beyond the last riser), facing down the stairs (-x);
  # 0.9289 m: the nominal base height of the shipped biped.
  base_position: [1.2, 0.0, 1.1289]
  base_rpy: [0.0, 0.0, 3.141592653589793]
world:
  time_step: 0.001
  method: dantzig
terrain:
  type: stairs
  stair_start: 0.15
  stair_rise: 0.05
  stair_run: 0.3
  stair_count: 4
  stair_landing: 1.0
  stair_width: 2.0
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: walking
  rate: 1000
  config:
    plan: planners/plans/stairs_down.yaml
    generator: preview
    stabilizer: {type: zmp_admittance, k_x: 8.0, k_p: 1.5, max_com_offset: 0.1}
log:
  rate: 200
