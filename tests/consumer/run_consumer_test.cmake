# Script mode: installs this build into a scratch prefix, then configures, builds and runs a
# consumer project against it with find_package(oasis CONFIG). Any failing step fails the test
# with its output.
#   OASIS_BINARY_DIR, CONSUMER_SOURCE_DIR, SCRATCH_DIR: the build, the project, a scratch folder
#   PROGRAM: the project's executable; EXPECTED: a regex its output must match
#   CONFIGURE_ARGS (optional, ';'-separated): more arguments for configuring the project
#   FORBIDDEN_LIBRARY (optional): a regex no library `ldd` lists for the program may match
file(REMOVE_RECURSE ${SCRATCH_DIR})
function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
                  ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "consumer test: ${name} failed (${result}):\n${output}")
  endif()
  message(STATUS "${name}: ok")
  set(last_output "${output}" PARENT_SCOPE)
endfunction()
run_step(install ${CMAKE_COMMAND} --install ${OASIS_BINARY_DIR} --prefix ${SCRATCH_DIR}/prefix)
run_step(configure ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${SCRATCH_DIR}/build
         -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${SCRATCH_DIR}/prefix ${CONFIGURE_ARGS})
run_step(build ${CMAKE_COMMAND} --build ${SCRATCH_DIR}/build)
run_step(run ${SCRATCH_DIR}/build/${PROGRAM})
message(STATUS "${last_output}")
if(NOT last_output MATCHES "${EXPECTED}")
  message(FATAL_ERROR "consumer test: unexpected output: ${last_output}")
endif()
if(FORBIDDEN_LIBRARY)
  run_step(ldd ldd ${SCRATCH_DIR}/build/${PROGRAM})
  message(STATUS "${last_output}")
  if(last_output MATCHES "${FORBIDDEN_LIBRARY}")
    message(FATAL_ERROR "consumer test: ${PROGRAM} loads ${FORBIDDEN_LIBRARY}:\n${last_output}")
  endif()
  if(NOT last_output MATCHES "liboasis_")
    message(FATAL_ERROR "consumer test: ldd lists no oasis library:\n${last_output}")
  endif()
endif()
