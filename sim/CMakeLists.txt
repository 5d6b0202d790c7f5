# walk::sim: ODE world, URDF -> ODE robot, sensors, disturbances, terrain, logging.
walk_add_library(sim PUBLIC_DEPS walk::core PRIVATE_DEPS PkgConfig::ODE walk_dep_urdfdom yaml-cpp)
# cli/<program>.cpp -> <program> (walk-sim); only the programs compose planners + stabilizers + sim.
walk_add_programs(${CMAKE_CURRENT_SOURCE_DIR}/cli
  LIBS walk::sim walk::planners walk::stabilizers walk::models walk::core)
