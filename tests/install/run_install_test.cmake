# Install the built walk into a scratch prefix, then build and run a downstream project that
# uses find_package(walk) and links walk::core. Fails on any step.
file(REMOVE_RECURSE ${WALK_SCRATCH})
function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run_step(${CMAKE_COMMAND} --install ${WALK_BINARY_DIR} --prefix ${WALK_SCRATCH}/prefix)
run_step(${CMAKE_COMMAND} -S ${WALK_DOWNSTREAM_SOURCE} -B ${WALK_SCRATCH}/build
         -DCMAKE_PREFIX_PATH=${WALK_SCRATCH}/prefix -DCMAKE_BUILD_TYPE=Release)
run_step(${CMAKE_COMMAND} --build ${WALK_SCRATCH}/build)
# Run the downstream program against the installed data (not the source tree).
run_step(${CMAKE_COMMAND} -E env WALK_DATA_DIR=${WALK_SCRATCH}/prefix/share/walk
         ${WALK_SCRATCH}/build/downstream)
