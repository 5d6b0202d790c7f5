# The biped walking the default flat footstep plan (planners/plans/default.yaml) over rough
# ground: 0.2 m tiles with tops uniform in +-1 cm about the initial sole height (rough_amplitude
# 0.02 from height -0.01), unknown to the plan and the controller. The grid is moved by 0.1 m
# along x (rough_offset) so that each planned footprint (x = 0.2 k, y = +-0.1) lies inside one
# tile: a sole never rests on a tile edge. Touch-down from the sole F/T sensors absorbs the
# heights: an early contact stops lowering the foot, a late one keeps descending, and the foot
# stays at the height where it found the ground for its stance. Other seeds:
# --set terrain.rough_seed=N; other stabilizers: --set "controller.config.stabilizer={type: dcm_feedback}".
# The tiles under the start are level (rough_flat_start), so the robot starts standing rather
# than dropped onto two heights.
# Status (issue 12): with seeds 1-3 each generator (preview, dcm) x stabilizer (zmp_admittance,
# dcm_feedback) walks all 10 steps, every landing within 5.3 mm of the plan
# (biped_walk_plans.experiments.yaml, rough_1cm_seed_*). Tile edges under the soles
# (--set "terrain.rough_offset=[X, 0]", the edge X from the sole centre along x, X - 0.2 when
# X > 0.1): the landing compliance (controller.config.sole_compliance) walks edges 8 cm from
# the centre within 1 cm in 7 of 8 cells; edges within 4 cm of the centre still tip the robot
# (biped_walk_uneven.experiments.yaml).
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
  rough_offset: [0.1, 0]
  rough_flat_start: 0.1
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
