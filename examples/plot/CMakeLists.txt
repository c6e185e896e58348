# oasis::plot — the programs' pictures (PNG line plots, maps), drawn with OpenCV. Internal to the
# examples (static, not installed), so the installed oasis package does not depend on OpenCV.
#
# Debian's split packages (libopencv-{core,imgproc,imgcodecs}-dev) ship the headers and libraries
# but no OpenCVConfig.cmake (only the libopencv-dev metapackage does), so when the config is
# missing the three modules are found by hand. Either way opencv_core, opencv_imgproc and
# opencv_imgcodecs are global imported targets, usable by the tests too.
find_package(OpenCV 4 QUIET COMPONENTS core imgproc imgcodecs)
if(OpenCV_FOUND)
  foreach(module core imgproc imgcodecs)
    get_target_property(oasis_plot_imported_global opencv_${module} IMPORTED_GLOBAL)
    if(NOT oasis_plot_imported_global)
      set_target_properties(opencv_${module} PROPERTIES IMPORTED_GLOBAL TRUE)
    endif()
  endforeach()
else()
  find_path(OASIS_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
  if(NOT OASIS_OPENCV_INCLUDE_DIR)
    message(FATAL_ERROR "OpenCV 4 not found: install libopencv-core-dev libopencv-imgproc-dev "
                        "libopencv-imgcodecs-dev")
  endif()
  foreach(module core imgproc imgcodecs)
    find_library(OASIS_OPENCV_${module}_LIBRARY opencv_${module})
    if(NOT OASIS_OPENCV_${module}_LIBRARY)
      message(FATAL_ERROR "OpenCV 4 library opencv_${module} not found: install "
                          "libopencv-${module}-dev")
    endif()
    if(NOT TARGET opencv_${module})
      add_library(opencv_${module} UNKNOWN IMPORTED GLOBAL)
      set_target_properties(opencv_${module} PROPERTIES
        IMPORTED_LOCATION ${OASIS_OPENCV_${module}_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${OASIS_OPENCV_INCLUDE_DIR})
    endif()
  endforeach()
  set_property(TARGET opencv_imgproc APPEND PROPERTY INTERFACE_LINK_LIBRARIES opencv_core)
  set_property(TARGET opencv_imgcodecs APPEND PROPERTY INTERFACE_LINK_LIBRARIES
    opencv_imgproc opencv_core)
endif()

file(GLOB OASIS_PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(oasis_plot STATIC ${OASIS_PLOT_SOURCES})
add_library(oasis::plot ALIAS oasis_plot)
target_include_directories(oasis_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oasis_plot PUBLIC oasis::core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_options(oasis_plot PRIVATE -Wall -Wextra)
