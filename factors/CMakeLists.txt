# oasis::factors — the measurement models: residuals, analytic Jacobians and information, Eigen
# only. Their Ceres adapters (the cost function and the SE(3) manifold) are the backend's, in
# oasis::core.
file(GLOB OASIS_FACTORS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
oasis_add_library(NAME factors INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES ${OASIS_FACTORS_SOURCES}
  PUBLIC_DEPS oasis::base)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
