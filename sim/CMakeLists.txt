# walk::sim: ODE world, URDF -> ODE robot, sensors, disturbances, terrain, logging.
walk_add_library(sim PUBLIC_DEPS walk::core PRIVATE_DEPS PkgConfig::ODE walk_dep_urdfdom yaml-cpp)
