# A tiny downstream project built against an installed walk (see run_install_test.cmake).
cmake_minimum_required(VERSION 3.22)
project(walk_downstream LANGUAGES CXX)
find_package(walk REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE walk::core)
