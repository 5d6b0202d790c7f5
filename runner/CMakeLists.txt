# walk::runner: the closed loops. Controllers composed of the estimator, pattern generators,
# stabilizers and the joint layer (whole-body IK, J^T f), registered by name for scenarios, and
# the experiment runner behind `walk-sim compare`. The only library that composes planners,
# stabilizers and sim.
walk_add_library(runner
  PUBLIC_DEPS walk::sim walk::stabilizers walk::planners walk::models walk::core
  PRIVATE_DEPS yaml-cpp)
# cli/<program>.cpp -> <program> (walk-sim).
walk_add_programs(${CMAKE_CURRENT_SOURCE_DIR}/cli
  LIBS walk::runner walk::sim walk::planners walk::stabilizers walk::models walk::core)
