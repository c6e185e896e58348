# ctest "ConsumerProject": installs this build into a scratch prefix, then configures, builds and
# runs tests/consumer against it with find_package(oasis CONFIG).
add_test(NAME ConsumerProject
  COMMAND ${CMAKE_COMMAND}
    -DOASIS_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_LIST_DIR}
    -DSCRATCH_DIR=${PROJECT_BINARY_DIR}/consumer_test
    -P ${CMAKE_CURRENT_LIST_DIR}/run_consumer_test.cmake)
set_tests_properties(ConsumerProject PROPERTIES LABELS consumer TIMEOUT 600)
