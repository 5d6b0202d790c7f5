# The biped walking the default footstep plan (planners/plans/default.yaml: 10 steps of 0.2 m,
# 0.8 s single and 0.2 s double support) under the `walking` controller: ZMP preview control
# for the pattern, zmp_admittance, whole-body IK to the joint servos with gravity feed-forward.
# Other choices: --set controller.config.generator=dcm,
# --set "controller.config.stabilizer={type: dcm_feedback}" (its desired ZMP tracked by Choi's
# CoM-ZMP admittance about the pattern, runner/zmp_tracking.hpp), --set controller.config.steps=4,
# --set "controller.config.step_adaptation={enabled: true}" (push recovery by stepping).
name: biped_walk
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
  type: plane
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
