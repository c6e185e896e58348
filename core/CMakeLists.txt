# oasis::base — Status, Pose3 and SO(3) maths (Eigen only); oasis::core — the SLAM backend.
file(GLOB OASIS_BASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/base/*.cc)
oasis_add_library(NAME base INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES ${OASIS_BASE_SOURCES}
  PUBLIC_DEPS Eigen3::Eigen)

file(GLOB OASIS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
if(OASIS_CORE_SOURCES)
  oasis_add_library(NAME core INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
    SOURCES ${OASIS_CORE_SOURCES}
    PUBLIC_DEPS oasis::base oasis::factors
    PRIVATE_DEPS Ceres::ceres CHOLMOD::CHOLMOD glog::glog)
endif()
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
