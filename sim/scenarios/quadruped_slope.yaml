# The quadruped on a 15 degree slope under `quadruped_mpc`: it trots in place while the floor
# tilts from level to 15 degrees uphill along +x (1 s to 3 s), then trots up at 0.5 m/s. The
# controller sees the slope only through its feet: the plane fit through the last touch-down
# points (seed 002) puts the footholds and the CoM height on it and pitches the body to it.
# Downhill: --set terrain.tilt_angle=0.2618 (the +x side goes down).
name: quadruped_slope
duration: 7.0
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
  type: tilting
  tilt_axis: 1.5708        # the axis along world +y: the plate turns in the x-z plane
  tilt_angle: -0.2618      # -15 degrees about +y: +x rises
  tilt_start: 1.0
  tilt_duration: 2.0
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: quadruped_mpc
  rate: 1000
  config:
    commands:
      - {time: 0.0, gait: stand}
      - {time: 0.5, gait: trot}
      - {time: 3.5, gait: trot, velocity: [0.5, 0.0]}
log:
  rate: 200
