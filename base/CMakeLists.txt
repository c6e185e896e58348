# oasis::base — Status/StatusOr, Pose3 and SO(3) maths, node ids, exact number text and the one
# number parser, enum names, atomic file writes. Eigen only: the layer every other library is on.
file(GLOB OASIS_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
oasis_add_library(NAME base INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES ${OASIS_BASE_SOURCES}
  PUBLIC_DEPS Eigen3::Eigen)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
