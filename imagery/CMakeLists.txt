# oasis::imagery — the visual front end: image saliency from an online ORB vocabulary and
# two-view registration of calibrated images, with OpenCV. A library of the example programs,
# tests and benchmarks (static, not installed): the installed oasis libraries do not depend on
# OpenCV.
if(NOT TARGET oasis::core)
  return()
endif()
include(OasisOpenCV)
oasis_find_opencv(MODULES core imgproc imgcodecs flann features2d calib3d)

file(GLOB OASIS_IMAGERY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(oasis_imagery STATIC ${OASIS_IMAGERY_SOURCES})
add_library(oasis::imagery ALIAS oasis_imagery)
target_include_directories(oasis_imagery PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oasis_imagery PUBLIC oasis::core opencv_core
  PRIVATE opencv_calib3d opencv_features2d opencv_imgcodecs opencv_imgproc)
target_compile_options(oasis_imagery PRIVATE -Wall -Wextra)
