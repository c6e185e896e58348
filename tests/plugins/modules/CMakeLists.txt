# Test-only plugin modules loaded by plugin_loader_test, and the check that the plugin-facing
# headers need no Ceres, glog, gflags or CHOLMOD header (plugin_headers_test.cmake).

# A MODULE library (dlopen only) lib<name>.so in the build's lib folder, from <name>.cc.
function(oasis_test_plugin_module name)
  add_library(${name} MODULE ${name}.cc)
  target_link_libraries(${name} PRIVATE oasis::plugins)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GNU-unique symbols would keep the module mapped after dlclose; the test checks unloading.
    target_compile_options(${name} PRIVATE -fno-gnu-unique)
  endif()
  add_dependencies(oasis_plugin_loader_test ${name})
  string(TOUPPER ${name} upper)
  target_compile_definitions(oasis_plugin_loader_test PRIVATE
    ${upper}_PATH="$<TARGET_FILE:${name}>")
endfunction()

if(TARGET oasis_plugin_loader_test)
  oasis_test_plugin_module(oasis_test_plugins_module)
  oasis_test_plugin_module(oasis_test_wrong_abi_module)
  oasis_test_plugin_module(oasis_test_no_register_module)
  oasis_test_plugin_module(oasis_test_failing_register_module)
  if(TARGET oasis_custom_plugin)
    add_dependencies(oasis_plugin_loader_test oasis_custom_plugin)
    target_compile_definitions(oasis_plugin_loader_test PRIVATE
      OASIS_CUSTOM_PLUGIN_PATH="$<TARGET_FILE:oasis_custom_plugin>")
  endif()
endif()

# oasis_add_header_check(<test> HEADER_ROOTS ... HEADERS ... INCLUDE_DIRS ...): a ctest running
# plugin_headers_test.cmake on those headers with only those include folders.
set(OASIS_FORBIDDEN_HEADER_FOLDERS ceres glog gflags suitesparse)
function(oasis_add_header_check test)
  cmake_parse_arguments(ARG "" "" "HEADER_ROOTS;HEADERS;INCLUDE_DIRS" ${ARGN})
  set(config ${CMAKE_CURRENT_BINARY_DIR}/${test}.cmake)
  file(WRITE ${config}
    "set(COMPILER \"${CMAKE_CXX_COMPILER}\")\n"
    "set(WORK_DIR \"${CMAKE_CURRENT_BINARY_DIR}/${test}\")\n"
    "set(HEADER_ROOTS \"${ARG_HEADER_ROOTS}\")\n"
    "set(HEADERS \"${ARG_HEADERS}\")\n"
    "set(INCLUDE_DIRS \"${ARG_INCLUDE_DIRS}\")\n"
    "set(FORBIDDEN \"${OASIS_FORBIDDEN_HEADER_FOLDERS}\")\n")
  add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} -DCONFIG=${config}
    -P ${PROJECT_SOURCE_DIR}/tests/plugins/plugin_headers_test.cmake)
  set_tests_properties(${test} PROPERTIES LABELS plugins)
endfunction()

get_target_property(eigen_include_dirs Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(oasis_include_dirs ${eigen_include_dirs} ${PROJECT_SOURCE_DIR}/base/include
  ${PROJECT_SOURCE_DIR}/core/include ${PROJECT_SOURCE_DIR}/factors/include
  ${PROJECT_SOURCE_DIR}/planning/include ${PROJECT_SOURCE_DIR}/plugins/include)

# Every header of plugins/, planning/, base/ and factors/, and the snapshot headers a plugin sees.
oasis_add_header_check(PluginHeadersAreCeresFree
  HEADER_ROOTS ${PROJECT_SOURCE_DIR}/plugins/include ${PROJECT_SOURCE_DIR}/planning/include
               ${PROJECT_SOURCE_DIR}/base/include ${PROJECT_SOURCE_DIR}/factors/include
  HEADERS oasis/core/information_snapshot.h oasis/core/snapshot_builder.h
          oasis/core/covariance_recovery.h
  INCLUDE_DIRS ${oasis_include_dirs})

# The check itself can fail: a header that reaches <ceres/version.h> through another header is
# reported with its include chain.
oasis_add_header_check(PluginHeadersCheckCatchesCeres
  HEADER_ROOTS ${CMAKE_CURRENT_SOURCE_DIR}/leaky_headers
  INCLUDE_DIRS ${oasis_include_dirs} ${CMAKE_CURRENT_SOURCE_DIR}/leaky_headers
               ${CMAKE_CURRENT_SOURCE_DIR}/leaky_inner)
set_tests_properties(PluginHeadersCheckCatchesCeres PROPERTIES PASS_REGULAR_EXPRESSION
  "include forbidden headers.*/leaky_wrapper\\.h -> [^\n]*/leaky_inner\\.h -> [^\n]*/ceres/version\\.h")

# The active SLAM plugin's loadable module, loaded by active_slam_plugin_test.
if(TARGET oasis_active_slam_plugin_test AND TARGET oasis_active_slam_plugin)
  add_dependencies(oasis_active_slam_plugin_test oasis_active_slam_plugin)
  target_compile_definitions(oasis_active_slam_plugin_test PRIVATE
    OASIS_ACTIVE_SLAM_MODULE_PATH="$<TARGET_FILE:oasis_active_slam_plugin>")
endif()
