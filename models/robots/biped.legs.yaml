# Feet of biped.urdf (read by walk::RobotModel beside the URDF): the sole frames, at the centre
# of each sole plate's bottom face, and the sole rectangle (the collision box of r_sole / l_sole:
# walk::robots::kBipedSoleLength x kBipedSoleWidth). Legs are ordered right, left.
feet:
  - {frame: r_sole, sole_length: 0.19, sole_width: 0.095}
  - {frame: l_sole, sole_length: 0.19, sole_width: 0.095}
