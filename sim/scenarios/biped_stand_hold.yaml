# The biped standing still on flat ground under the `hold` controller (joint PD to the
# nominal knees-bent stance).
name: biped_stand_hold
duration: 3.0
seed: 1
robot:
  urdf: models/robots/biped.urdf
  base: floating
  posture: nominal          # walk::robots::bipedNominalStance(), pelvis at its nominal height
  feet: [r_sole, l_sole]
  actuation: servo
# Solver: QuickStep (projected Gauss-Seidel) with 8 sweeps, no over-relaxation (sor 1.0) and
# warm-started joints (0.9 of the last step's joint wrenches and motor torques): 4-5x faster
# than the exact Dantzig LCP, and it stands still (tests/sim/test_standing.cpp bounds the
# drift); over-relaxation 1.3 or no warm start let the robot sag and creep (sim/README.md).
world:
  time_step: 0.001
  method: quickstep
  iterations: 8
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
  config: {kp: 3000, kd: 300}
log:
  rate: 1000
