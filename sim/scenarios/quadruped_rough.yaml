# The quadruped trotting at 0.5 m/s under `quadruped_mpc` over rough ground: 0.2 m tiles with
# tops uniform within +-2 cm of the ground plane (issue 13). The controller is not told the
# terrain: late and early touch-downs and the ground plane fit handle it.
name: quadruped_rough
duration: 5.0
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
  type: rough
  height: -0.02
  rough_amplitude: 0.04
  rough_cell: 0.2
  rough_extent: 8.0
  rough_seed: 3
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: quadruped_mpc
  rate: 1000
  config:
    commands:
      - {time: 0.0, gait: stand}
      - {time: 0.5, gait: trot, velocity: [0.5, 0.0]}
log:
  rate: 200
