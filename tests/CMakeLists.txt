# Every tests/<component>/<name>.cpp is one GoogleTest executable <component>_<name>;
# every tests/bench/<name>.cpp one Google Benchmark program bench_<name> (not run by ctest).
include(GoogleTest)
set(WALK_ALL_LIBS walk::core walk::models walk::planners walk::stabilizers walk::sim walk::runner)

foreach(component core models planners stabilizers sim runner)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/*.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    set(exe ${component}_${name})
    add_executable(${exe} ${src})
    target_link_libraries(${exe} PRIVATE ${WALK_ALL_LIBS} walk_dep_kdl walk_dep_urdfdom
                          yaml-cpp PkgConfig::IPOPT PkgConfig::ODE GTest::gtest GTest::gtest_main)
    target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${exe} PRIVATE
      WALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WALK_BINARY_DIR="${PROJECT_BINARY_DIR}")
    # Prefixed with the executable: a test compiled into two executables (the QP suites with
    # and without the generic kernels) gets two distinct names.
    gtest_discover_tests(${exe} TEST_PREFIX "${exe}." DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${component})
  endforeach()
endforeach()

# Fuzz targets, their regression inputs (a test) and the libFuzzer programs (by hand).
add_subdirectory(fuzz)

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE ${WALK_ALL_LIBS} walk_dep_kdl walk_dep_urdfdom
                        PkgConfig::IPOPT PkgConfig::ODE benchmark::benchmark)
  target_include_directories(bench_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(bench_${name} PRIVATE WALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The installed tree works for a downstream project: install walk into a scratch prefix, then
# configure, build and run tests/install/ against it.
add_test(NAME install_downstream_project
  COMMAND ${CMAKE_COMMAND}
    -DWALK_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DWALK_DOWNSTREAM_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install
    -DWALK_SCRATCH=${PROJECT_BINARY_DIR}/install_test
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
set_tests_properties(install_downstream_project PROPERTIES LABELS install TIMEOUT 600)
