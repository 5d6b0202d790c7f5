# walk::planners: footstep plans, preview control, DCM planner, convex MPC, gait, foot placement.
walk_add_library(planners PUBLIC_DEPS walk::models walk::core)
# cli/<program>.cpp -> <program> (walk-pattern, walk-mpc)
walk_add_programs(${CMAKE_CURRENT_SOURCE_DIR}/cli LIBS walk::planners walk::models walk::core)
