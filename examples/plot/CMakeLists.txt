# oasis::plot — the programs' pictures (PNG line plots, maps), drawn with OpenCV. Internal to the
# examples (static, not installed), so the installed oasis package does not depend on OpenCV.
#
# The OpenCV modules are global imported targets (cmake/OasisOpenCV.cmake), usable by the tests too.
include(OasisOpenCV)
oasis_find_opencv(MODULES core imgproc imgcodecs)

file(GLOB OASIS_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(oasis_plot STATIC ${OASIS_PLOT_SOURCES})
add_library(oasis::plot ALIAS oasis_plot)
target_include_directories(oasis_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oasis_plot PUBLIC oasis::core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_options(oasis_plot PRIVATE -Wall -Wextra)
