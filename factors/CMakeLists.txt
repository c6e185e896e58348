# oasis::factors — the measurement models (Eigen-only evaluation) and their Ceres adapters.
file(GLOB OASIS_FACTORS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
oasis_add_library(NAME factors INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES ${OASIS_FACTORS_SOURCES}
  PUBLIC_DEPS oasis::base Ceres::ceres)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
