# The biped climbing four stairs of 5 cm under the `walking` controller, from the footstep plan
# planners/plans/stairs_up.yaml (per-step sole heights; the controller never sees the terrain):
# step-to, one tread of 0.3 m per pair of steps, the first riser 0.15 m ahead of the feet, the
# last pair on the top landing 0.2 m up. ZMP preview control, zmp_admittance, whole-body IK to
# the joint servos with gravity feed-forward; touch-down from the sole F/T sensors.
# Fewer stairs: --set controller.config.steps=4 (two treads). Downstairs: biped_stairs_down.yaml.
name: biped_stairs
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
    plan: planners/plans/stairs_up.yaml
    generator: preview
    stabilizer: {type: zmp_admittance, k_x: 8.0, k_p: 1.5, max_com_offset: 0.1}
log:
  rate: 200
