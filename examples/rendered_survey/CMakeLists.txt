# oasis::rendered_survey — rendered imagery for the survey simulator: a photograph textured onto
# the surveyed surface (blurred where it is not salient), the camera's view rendered from the true
# pose, and a KeyframeImagery that takes saliency and registrations from those images
# (oasis_compare --imagery=rendered). Internal to the examples (static, not installed).
include(OasisOpenCV)
oasis_find_opencv(MODULES core imgproc imgcodecs)

file(GLOB OASIS_RENDERED_SURVEY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(oasis_rendered_survey STATIC ${OASIS_RENDERED_SURVEY_SOURCES})
add_library(oasis::rendered_survey ALIAS oasis_rendered_survey)
target_include_directories(oasis_rendered_survey PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oasis_rendered_survey PUBLIC oasis::imagery oasis::survey opencv_core gflags
  PRIVATE opencv_imgproc opencv_imgcodecs)
target_compile_definitions(oasis_rendered_survey PRIVATE OASIS_SHARED_DATA_DIR="${OASIS_SHARED_DATA_DIR}")
target_compile_options(oasis_rendered_survey PRIVATE -Wall -Wextra)
