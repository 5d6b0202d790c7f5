cmake_minimum_required(VERSION 3.22)
project(walk VERSION 0.1.0 LANGUAGES C CXX)

# walk: a C++20 research library for legged locomotion.
# One library target per folder (walk::core, walk::models, ...), all made by walk_add_library().

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(BUILD_SHARED_LIBS "Build walk as shared libraries" ON)
option(WALK_BUILD_TESTS "Build the unit tests and benchmarks" ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Installed programs and libraries find the walk libraries relative to themselves
# ($ORIGIN/../lib), so an install at any prefix (cmake --install build --prefix P) runs.
file(RELATIVE_PATH walk_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${walk_bin_to_lib};$ORIGIN")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(WalkDependencies)
include(WalkAddLibrary)

# Where the shipped data (robots, scenarios, plans) is found at run time: the source tree for
# the build tree, the installed share folder otherwise (see walk/core/data_path.hpp).
set(WALK_SOURCE_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(WALK_INSTALL_DATA_DIR ${CMAKE_INSTALL_FULL_DATADIR}/walk)

add_subdirectory(libwalk)
add_subdirectory(models)
add_subdirectory(planners)
add_subdirectory(stabilizers)
add_subdirectory(sim)
add_subdirectory(runner)

if(WALK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# CMake package: find_package(walk) then target_link_libraries(x walk::core)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/walkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/walkConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walk)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/walkConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(EXPORT walkTargets NAMESPACE walk:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walk)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/walkConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/walkConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walk)
install(DIRECTORY models/robots DESTINATION ${CMAKE_INSTALL_DATADIR}/walk/models)
install(DIRECTORY sim/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/walk/sim OPTIONAL)
