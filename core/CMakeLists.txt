# oasis::snapshot — the linearized information snapshot, its builder for any SLAM system, and
# covariance recovery by sparse Cholesky (CHOLMOD). No Ceres: what a planner or plugin needs.
file(GLOB OASIS_SNAPSHOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/snapshot/*.cc)
oasis_add_library(NAME snapshot INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES ${OASIS_SNAPSHOT_SOURCES}
  PUBLIC_DEPS oasis::base
  PRIVATE_DEPS CHOLMOD::CHOLMOD)
# Headers for oasis' own sources and tests, not installed: the CHOLMOD handles, and the backend's
# Ceres cost function and SE(3) manifold.
set(OASIS_CORE_INTERNAL_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/internal CACHE INTERNAL "")
target_include_directories(oasis_snapshot PRIVATE ${OASIS_CORE_INTERNAL_INCLUDE_DIR})

# oasis::core — the SLAM backend on Ceres: the pose graph, its optimization, g2o and TUM files.
file(GLOB OASIS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
if(OASIS_CORE_SOURCES)
  oasis_add_library(NAME core INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
    SOURCES ${OASIS_CORE_SOURCES}
    PUBLIC_DEPS oasis::base oasis::snapshot oasis::factors
    PRIVATE_DEPS Ceres::ceres CHOLMOD::CHOLMOD glog::glog)
  target_include_directories(oasis_core PRIVATE ${OASIS_CORE_INTERNAL_INCLUDE_DIR})
endif()
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
