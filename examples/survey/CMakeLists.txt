# oasis::survey — the survey simulator (world, vehicle and sensors, nominal policy, strategies,
# SLAM driven through the plugin API), shared by oasis_survey, oasis_compare, tests and
# benchmarks. Internal to the examples (static, not installed).
file(GLOB OASIS_SURVEY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(oasis_survey_simulator STATIC ${OASIS_SURVEY_SOURCES})
add_library(oasis::survey ALIAS oasis_survey_simulator)
target_include_directories(oasis_survey_simulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oasis_survey_simulator PUBLIC oasis::core oasis::planning oasis::plugins
  oasis::examples_common oasis::plot glog::glog)
target_compile_options(oasis_survey_simulator PRIVATE -Wall -Wextra)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/oasis_survey.cc)
  oasis_add_program(oasis_survey SOURCES oasis_survey.cc DEPS oasis::survey oasis::rendered_survey gflags glog::glog)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/oasis_compare.cc)
  oasis_add_program(oasis_compare SOURCES oasis_compare.cc DEPS oasis::survey oasis::rendered_survey gflags glog::glog)
endif()
