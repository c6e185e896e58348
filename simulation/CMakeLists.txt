# The survey simulator and its rendered imagery: libraries of the example programs, tests and
# benchmarks (static, not installed).
if(NOT TARGET oasis::plugins)
  return()
endif()

# oasis::survey — the survey simulator (world, vehicle and sensors, nominal policy, strategies,
# SLAM driven through the plugin API), shared by oasis_survey, oasis_compare, tests and
# benchmarks.
file(GLOB OASIS_SURVEY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/survey/src/*.cc)
add_library(oasis_survey_simulator STATIC ${OASIS_SURVEY_SOURCES})
add_library(oasis::survey ALIAS oasis_survey_simulator)
target_include_directories(oasis_survey_simulator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/survey/include)
target_link_libraries(oasis_survey_simulator PUBLIC oasis::core oasis::planning oasis::plugins
  oasis::support glog::glog)
target_compile_options(oasis_survey_simulator PRIVATE -Wall -Wextra)

# oasis::rendered_survey — rendered imagery for the simulator: a photograph textured onto the
# surveyed surface (blurred where it is not salient), the camera's view rendered from the true
# pose, and a KeyframeImagery that takes saliency and registrations from those images
# (oasis_compare --imagery=rendered).
if(TARGET oasis::imagery)
  include(OasisOpenCV)
  oasis_find_opencv(MODULES core imgproc imgcodecs)
  file(GLOB OASIS_RENDERED_SURVEY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rendered/src/*.cc)
  add_library(oasis_rendered_survey STATIC ${OASIS_RENDERED_SURVEY_SOURCES})
  add_library(oasis::rendered_survey ALIAS oasis_rendered_survey)
  target_include_directories(oasis_rendered_survey PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/rendered/include)
  target_link_libraries(oasis_rendered_survey PUBLIC oasis::imagery oasis::survey opencv_core gflags
    PRIVATE opencv_imgproc opencv_imgcodecs)
  target_compile_definitions(oasis_rendered_survey PRIVATE OASIS_SHARED_DATA_DIR="${OASIS_SHARED_DATA_DIR}")
  target_compile_options(oasis_rendered_survey PRIVATE -Wall -Wextra)
endif()
