# The biped walking the default flat footstep plan (planners/plans/default.yaml) over rough
# ground: 0.2 m tiles with tops uniform in +-1 cm about the initial sole height (rough_amplitude
# 0.02 from height -0.01), unknown to the plan and the controller; touch-down from the sole F/T
# sensors (early contact: stop lowering; late contact: keep descending) and the stance feet's
# admittance (on with zmp_admittance) absorb the differences. Other seeds:
# --set terrain.rough_seed=N.
# Status (issue 12): does not walk yet. Seed 1 fails after 1 step, seeds 2 and 3 already while
# standing (at 1.05 s and 1.34 s): the estimated CoM leaves the pattern by more than
# tracking_limit (0.05 m). The 0.19 m soles straddle tile edges (0.2 m cells, edges on x = 0
# and y = 0, +-0.2 m), so the robot starts rocking on uneven support. With
# --set terrain.rough_cell=0.3 --set terrain.rough_extent=6.3 both initial soles stand on one
# tile and the robot stands, but fails the same way after 1-3 steps (seeds 1-3).
name: biped_rough
duration: 14.0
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
  type: rough
  height: -0.01
  rough_amplitude: 0.02
  rough_cell: 0.2
  rough_extent: 6.0
  rough_seed: 1
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: walking
  rate: 1000
  config:
    plan: planners/plans/default.yaml
    generator: preview
    stabilizer: {type: zmp_admittance, k_x: 8.0, k_p: 1.5, max_com_offset: 0.1}
log:
  rate: 200
