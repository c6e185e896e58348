# oasis::planning — the active SLAM planner: saliency GP, link model, RRG, candidate evaluation.
# Eigen, the snapshot and the factors' Eigen-only models; no Ceres header.
file(GLOB OASIS_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
if(OASIS_PLANNING_SOURCES)
  oasis_add_library(NAME planning INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
    SOURCES ${OASIS_PLANNING_SOURCES}
    PUBLIC_DEPS oasis::core
    PRIVATE_DEPS CHOLMOD::CHOLMOD)
endif()
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
