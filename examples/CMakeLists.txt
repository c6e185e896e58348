# Shared helpers of the example programs and benchmarks (JSON output, ...).
if(NOT TARGET oasis::core)
  return()
endif()
file(GLOB OASIS_EXAMPLES_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/src/*.cc)
oasis_add_library(NAME examples_common INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/common/include
  SOURCES ${OASIS_EXAMPLES_COMMON_SOURCES}
  PUBLIC_DEPS oasis::core)

add_subdirectory(optimize)
add_subdirectory(custom_plugin)
if(TARGET oasis::planning)
  add_subdirectory(plot)
  add_subdirectory(imagery)
  if(TARGET oasis::plugins)
    add_subdirectory(plan)
    add_subdirectory(survey)
    add_subdirectory(rendered_survey)
  endif()
endif()
install(DIRECTORY common/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
