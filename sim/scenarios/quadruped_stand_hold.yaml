# The quadruped standing still on flat ground under the `hold` controller (joint PD to the
# nominal stance, feet below the hips).
name: quadruped_stand_hold
duration: 3.0
seed: 1
robot:
  urdf: models/robots/quadruped.urdf
  base: floating
  posture: nominal          # walk::robots::quadrupedNominalStance(), body at 0.30 m
  feet: [FR_foot, FL_foot, HR_foot, HL_foot]
  actuation: servo
# Solver: QuickStep (projected Gauss-Seidel) with 4 sweeps, no over-relaxation (sor 1.0) and
# warm-started joints (0.9 of the last step's joint wrenches and motor torques): 4-5x faster
# than the exact Dantzig LCP, and it stands still (tests/sim/test_standing.cpp bounds the
# drift); over-relaxation 1.3 or no warm start let the robot sag and creep (sim/README.md).
world:
  time_step: 0.001
  method: quickstep
  iterations: 4
  sor: 1.0
  warm_start: 0.9
  contact: {stiffness: 5.0e5, damping: 2.0e3, friction: 0.8, max_contacts: 4}
terrain:
  type: plane
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: hold
  rate: 1000
  config: {kp: 300, kd: 8}
log:
  rate: 1000
