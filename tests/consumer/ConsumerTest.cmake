# ctest "ConsumerProject": installs this build into a scratch prefix, then configures, builds and
# runs tests/consumer against it with find_package(oasis CONFIG).
add_test(NAME ConsumerProject
  COMMAND ${CMAKE_COMMAND}
    -DOASIS_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_LIST_DIR}
    -DSCRATCH_DIR=${PROJECT_BINARY_DIR}/consumer_test
    -DPROGRAM=consumer
    "-DEXPECTED=consumer: x of pose 2 = 2.000000"
    -P ${CMAKE_CURRENT_LIST_DIR}/run_consumer_test.cmake)
set_tests_properties(ConsumerProject PROPERTIES LABELS consumer TIMEOUT 600)

# ctest "ConsumerPluginsWithoutCeres": the same for tests/consumer_plugins, a program that links
# only oasis::plugins, configured with Ceres made unfindable; ldd must list no libceres. (Shared
# builds only: a static oasis links its private dependencies, Ceres among them, into the consumer.)
if(BUILD_SHARED_LIBS)
add_test(NAME ConsumerPluginsWithoutCeres
  COMMAND ${CMAKE_COMMAND}
    -DOASIS_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_LIST_DIR}/../consumer_plugins
    -DSCRATCH_DIR=${PROJECT_BINARY_DIR}/consumer_plugins_test
    -DPROGRAM=plugins_consumer
    "-DEXPECTED=plugins_consumer: (explore|revisit), predicted U [0-9.e+-]+ after 10 iterations"
    -DCONFIGURE_ARGS=-DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON
    -DFORBIDDEN_LIBRARY=libceres
    -P ${CMAKE_CURRENT_LIST_DIR}/run_consumer_test.cmake)
set_tests_properties(ConsumerPluginsWithoutCeres PROPERTIES LABELS consumer TIMEOUT 600)
endif()
