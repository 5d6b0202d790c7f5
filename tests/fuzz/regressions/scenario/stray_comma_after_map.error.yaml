{duration: 1.0, robot: {urdf: models/robots/quadruped.urdf, posture: nominal, feet: [FR_foot]}, controller: {type: hold, config: {kp: 300, kd: 8}}},
