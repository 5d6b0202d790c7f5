# The biped under `hold` standing on two platforms, one under each sole, that oscillate
# vertically out of phase by +-2 mm at 2 Hz (the DLR moving-platform experiment): the right
# platform z = 0.002 sin(4 pi t), the left z = 0.002 sin(4 pi t + pi). Peak platform
# acceleration A (2 pi f)^2 = 0.32 m/s^2.
name: biped_platforms_hold
duration: 5.0
seed: 1
robot:
  urdf: models/robots/biped.urdf
  base: floating
  posture: nominal          # soles at y = -+0.1 m, on the platform tops at t = 0
  feet: [r_sole, l_sole]
  actuation: servo
world:
  time_step: 0.001
  method: dantzig
terrain:
  type: platforms
  height: 0
  platforms:
    - {position: [0, -0.1], size: [0.3, 0.15, 0.1], amplitude: 0.002, frequency: 2, phase: 0}
    - {position: [0, 0.1], size: [0.3, 0.15, 0.1], amplitude: 0.002, frequency: 2,
       phase: 3.141592653589793}
sensors:
  imu: {link: imu, gyro_noise: 0.002, gyro_bias: 0.001, accel_noise: 0.02, accel_bias: 0.01}
controller:
  type: hold
  rate: 1000
  config: {kp: 3000, kd: 300}
fall: {non_foot_contact: true}
log:
  rate: 1000
