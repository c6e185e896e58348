# oasis::imagery — the visual front end: image saliency from an online ORB vocabulary and
# two-view registration of calibrated images, with OpenCV. Internal to the examples (static, not
# installed): the installed oasis libraries do not depend on OpenCV.
include(OasisOpenCV)
oasis_find_opencv(MODULES core imgproc imgcodecs flann features2d calib3d)

file(GLOB OASIS_IMAGERY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(oasis_imagery STATIC ${OASIS_IMAGERY_SOURCES})
add_library(oasis::imagery ALIAS oasis_imagery)
target_include_directories(oasis_imagery PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oasis_imagery PUBLIC oasis::core opencv_core
  PRIVATE opencv_calib3d opencv_features2d opencv_imgcodecs opencv_imgproc)
target_compile_options(oasis_imagery PRIVATE -Wall -Wextra)

oasis_add_program(oasis_register SOURCES oasis_register.cc
  DEPS oasis::imagery oasis::examples_common gflags glog::glog)
oasis_add_program(oasis_saliency SOURCES oasis_saliency.cc
  DEPS oasis::imagery oasis::examples_common gflags glog::glog)
