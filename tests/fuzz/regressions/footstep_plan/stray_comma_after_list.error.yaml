- {foot: right, position: [0.2, -0.1], yaw: 0.0}
- {foot: left, position: [0.4, 0.1], yaw: 0.0}
, {foot: right, position: [0.6, -0.1], yaw: 0.0}
