# walk::sim: ODE world, URDF -> ODE robot, sensors, disturbances, terrain, logging.
walk_add_library(sim PUBLIC_DEPS walk::core PRIVATE_DEPS PkgConfig::ODE walk_dep_urdfdom yaml-cpp)

# The reduced LCP solve of dWorldStep (src/ode_lcp_schur.cpp, walk/sim/ode_lcp.hpp) replaces
# ODE 0.16's internal dxSolveLCP by symbol interposition: it is compiled only when the ODE found
# by pkg-config is 0.16.x in double precision (dDOUBLE, sizeof(dReal) == 8). Otherwise the file
# is not built and ODE's solver runs unchanged (walk::sim::odeLcpReductionCompiled() is false).
option(WALK_ODE_LCP_REDUCTION
       "Reduce dWorldStep's LCP to its bounded rows (only with ODE 0.16.x, double precision)" ON)
set(walk_ode_lcp_reduction OFF)
set(walk_ode_lcp_reason "WALK_ODE_LCP_REDUCTION is OFF")
if(WALK_ODE_LCP_REDUCTION)
  if(NOT ODE_VERSION MATCHES "^0\\.16(\\.[0-9]+)*$")
    set(walk_ode_lcp_reason "ODE ${ODE_VERSION} is not 0.16.x")
  else()
    include(CheckCXXSourceCompiles)
    include(CMakePushCheckState)
    cmake_push_check_state(RESET)
    set(CMAKE_REQUIRED_INCLUDES ${ODE_INCLUDE_DIRS})
    list(JOIN ODE_CFLAGS_OTHER " " CMAKE_REQUIRED_FLAGS)
    set(CMAKE_REQUIRED_QUIET ON)
    check_cxx_source_compiles([=[
#include <ode/ode.h>
#if !defined(dDOUBLE) || defined(dSINGLE)
#error "ODE is not double precision"
#endif
static_assert(sizeof(dReal) == sizeof(double), "dReal is not double");
int main() { return 0; }
]=] WALK_ODE_IS_DOUBLE)
    cmake_pop_check_state()
    if(WALK_ODE_IS_DOUBLE)
      set(walk_ode_lcp_reduction ON)
    else()
      set(walk_ode_lcp_reason "ODE ${ODE_VERSION} is not double precision (dDOUBLE)")
    endif()
  endif()
endif()
if(walk_ode_lcp_reduction)
  message(STATUS "walk::sim: reduced dWorldStep LCP on (ODE ${ODE_VERSION}, double precision)")
  target_compile_definitions(walk_sim PRIVATE WALK_SIM_ODE_LCP_REDUCTION=1)
  target_link_libraries(walk_sim PRIVATE ${CMAKE_DL_LIBS})
else()
  message(STATUS "walk::sim: reduced dWorldStep LCP off (${walk_ode_lcp_reason}); ODE's solver")
  target_compile_definitions(walk_sim PRIVATE WALK_SIM_ODE_LCP_REDUCTION=0)
  set_source_files_properties(src/ode_lcp_schur.cpp PROPERTIES HEADER_FILE_ONLY ON)
endif()
