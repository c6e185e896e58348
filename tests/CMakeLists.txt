find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (tests/testing): reference-data lookup, numeric differentiation, graphs.
file(GLOB OASIS_TESTING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/testing/*.cc)
add_library(oasis_testing STATIC ${OASIS_TESTING_SOURCES})
target_include_directories(oasis_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(oasis_testing PUBLIC oasis::core oasis::planning GTest::gtest)
target_compile_definitions(oasis_testing PUBLIC
  OASIS_SHARED_DATA_DIR="${OASIS_SHARED_DATA_DIR}"
  OASIS_BINARY_DIR="${PROJECT_BINARY_DIR}"
  OASIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One test program per file: tests/<module>/<name>_test.cc -> oasis_<name>_test, each test case
# registered with ctest and labelled with its module. A test file links the module's library.
function(oasis_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  foreach(source ${sources})
    get_filename_component(name ${source} NAME_WE)
    set(target oasis_${name})
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE oasis_testing GTest::gtest_main ${ARGN})
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS ${module})
  endforeach()
endfunction()

oasis_module_tests(base oasis::base)
oasis_module_tests(factors oasis::factors Ceres::ceres)
if(TARGET oasis::core)
  oasis_module_tests(core oasis::core Ceres::ceres)
endif()
if(TARGET oasis::planning)
  oasis_module_tests(planning oasis::planning)
endif()
if(TARGET oasis::plugins)
  oasis_module_tests(plugins oasis::plugins)
  add_subdirectory(plugins/modules)
endif()
if(TARGET oasis_optimize)
  oasis_module_tests(examples)
  foreach(test_source ${CMAKE_CURRENT_SOURCE_DIR}/examples/oasis_optimize_test.cc)
    add_dependencies(oasis_oasis_optimize_test oasis_optimize)
  endforeach()
  if(TARGET oasis_plan AND TARGET oasis_oasis_plan_test)
    add_dependencies(oasis_oasis_plan_test oasis_plan)
  endif()
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/consumer/ConsumerTest.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/consumer/ConsumerTest.cmake)
endif()
