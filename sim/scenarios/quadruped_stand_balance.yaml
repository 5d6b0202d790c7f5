# The quadruped standing under `quadruped_balance` (MIT Cheetah 3 balance controller: PD on the
# CoM and orientation to a desired body wrench, the balance QP over the four feet, stance leg
# torques h - J^T f at 1 kHz) through a schedule of body poses, each held 1 s: roll +-0.2 rad,
# pitch +-0.2 rad, yaw +-0.3 rad, height +-5 cm about the starting height, then level again.
# The reference moves to each pose rate-limited and filtered (controller.config.reference).
# Measured (seeds 1-3; largest |error| from the ground truth over the last 0.4 s of each
# command, yaw relative to the start, height relative to the starting CoM height): roll and
# pitch at most 0.010 rad, yaw at most 0.027 rad, height at most 2.4 mm. walk-sim writes these
# errors per command into the run summary's `quadruped_pose` section (quadruped_pose_score.hpp).
name: quadruped_stand_balance
duration: 9.5
seed: 1
robot:
  urdf: models/robots/quadruped.urdf
  base: floating
  posture: nominal
  feet: [FR_foot, FL_foot, HR_foot, HL_foot]
  actuation: torque
world:
  time_step: 0.001
  method: dantzig
  contact: {stiffness: 5.0e5, damping: 2.0e3, friction: 0.8, max_contacts: 4}
terrain:
  type: plane
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: quadruped_balance
  rate: 1000
  config:
    commands:
      - {time: 0.0}
      - {time: 0.5, rpy: [0.2, 0, 0]}
      - {time: 1.5, rpy: [-0.2, 0, 0]}
      - {time: 2.5, rpy: [0, 0.2, 0]}
      - {time: 3.5, rpy: [0, -0.2, 0]}
      - {time: 4.5, rpy: [0, 0, 0.3]}
      - {time: 5.5, rpy: [0, 0, -0.3]}
      - {time: 6.5, rpy: [0, 0, 0], offset: [0, 0, 0.05]}
      - {time: 7.5, offset: [0, 0, -0.05]}
      - {time: 8.5, offset: [0, 0, 0]}
log:
  rate: 200
