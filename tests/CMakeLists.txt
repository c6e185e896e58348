find_package(GTest REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
include(GoogleTest)

# Shared test helpers (tests/testing): reference-data lookup, numeric differentiation, graphs.
file(GLOB OASIS_TESTING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/testing/*.cc)
add_library(oasis_testing STATIC ${OASIS_TESTING_SOURCES})
target_include_directories(oasis_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${OASIS_CORE_INTERNAL_INCLUDE_DIR})
target_link_libraries(oasis_testing PUBLIC oasis::core oasis::planning oasis::plugins Ceres::ceres GTest::gtest
  nlohmann_json::nlohmann_json)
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
if(TARGET oasis::support)
  oasis_module_tests(support oasis::support)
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
  if(TARGET oasis_survey AND TARGET oasis_compare AND TARGET oasis_oasis_survey_test)
    add_dependencies(oasis_oasis_survey_test oasis_survey oasis_compare)
  endif()
endif()
if(TARGET bench_candidate_eval AND TARGET bench_planning_event)
  oasis_module_tests(benchmarks)
  add_dependencies(oasis_bench_planning_test bench_candidate_eval bench_planning_event
    bench_stale_linearization)
  if(TARGET bench_predictions)
    add_dependencies(oasis_bench_predictions_test bench_predictions)
  endif()
  if(TARGET bench_tradeoff)
    add_dependencies(oasis_bench_tradeoff_test bench_tradeoff)
  endif()
endif()
if(TARGET oasis::survey)
  oasis_module_tests(survey oasis::survey)
endif()
if(TARGET oasis::imagery)
  oasis_module_tests(imagery oasis::imagery opencv_features2d opencv_imgproc opencv_core)
  if(TARGET oasis_register AND TARGET oasis_saliency)
    add_dependencies(oasis_imagery_programs_test oasis_register oasis_saliency)
  endif()
endif()
if(TARGET oasis::rendered_survey)
  oasis_module_tests(rendered_survey oasis::rendered_survey opencv_imgcodecs opencv_imgproc opencv_core)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/consumer/ConsumerTest.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/consumer/ConsumerTest.cmake)
endif()

# ctest "DrawPictures": scripts/draw_pictures.py on oasis_compare's files (tests/pictures), when a
# Python with matplotlib is found (cmake/OasisPython.cmake).
include(OasisPython)
oasis_find_picture_python()
if(OASIS_PICTURE_PYTHON AND TARGET oasis_compare)
  add_test(NAME DrawPictures
    COMMAND ${OASIS_PICTURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pictures/draw_pictures_test.py -v)
  set_tests_properties(DrawPictures PROPERTIES LABELS pictures TIMEOUT 600
    ENVIRONMENT "OASIS_BIN_DIR=$<TARGET_FILE_DIR:oasis_compare>;OASIS_SCRIPT=${PROJECT_SOURCE_DIR}/scripts/draw_pictures.py;OASIS_SCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/draw_pictures_test")
endif()

# ctest "PythonBindings": the module oasis (python/) from Python (tests/python), with a C++ program
# of reference marginals beside it.
if(TARGET oasis_python AND TARGET oasis_plan AND TARGET oasis_compare AND TARGET oasis_generate_graph)
  add_executable(oasis_marginals_reference python/marginals_reference.cc)
  target_link_libraries(oasis_marginals_reference PRIVATE oasis::core)
  add_test(NAME PythonBindings
    COMMAND ${Python3_EXECUTABLE} -m unittest -v test_oasis
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(PythonBindings PROPERTIES LABELS python TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;OASIS_BIN_DIR=${PROJECT_BINARY_DIR}/bin;OASIS_SOURCE_DIR=${PROJECT_SOURCE_DIR};OASIS_SCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/python_test;OPENBLAS_NUM_THREADS=1")
endif()
