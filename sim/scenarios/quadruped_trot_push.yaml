# The quadruped trotting at 0.5 m/s under `quadruped_mpc`, pushed sideways at the body at 2 s:
# 54 N for 0.1 s, 5.4 N s on 9.01 kg, a 0.6 m/s lateral velocity change (issue 13). The
# largest survived push: sim/scenarios/experiments/quadruped_terrain.experiments.yaml.
name: quadruped_trot_push
duration: 4.0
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
  type: quadruped_mpc
  rate: 1000
  config:
    commands:
      - {time: 0.0, gait: stand}
      - {time: 0.5, gait: trot, velocity: [0.5, 0.0]}
disturbances:
  - {type: push, link: body, point: [0, 0, 0], direction: [0, 1, 0], magnitude: 54,
     start: 2.0, duration: 0.1}
log:
  rate: 200
