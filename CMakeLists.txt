cmake_minimum_required(VERSION 3.18)
project(oasis VERSION 0.2.0 LANGUAGES CXX)

# oasis: Opportunistic Active SLAM for Inspection Surveys.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build oasis as shared libraries" ON)
option(OASIS_BUILD_TESTS "Build the unit tests" ON)
option(OASIS_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(OASIS_BUILD_EXAMPLES "Build the example programs" ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(CHOLMOD REQUIRED)
find_package(gflags REQUIRED)
find_package(glog REQUIRED)

# Where the shared reference data (public pose graphs, images) lives when the project sits next
# to it; tests and benchmarks skip with a message when it is absent.
set(OASIS_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the shared reference data (posegraphs/, images/)")

include(OasisTargets)
# The Python module (python/): on when pybind11 is found for a Python 3 with NumPy.
include(OasisPython)
oasis_find_pybind11()
option(OASIS_BUILD_PYTHON "Build the Python module oasis (pybind11)" ${pybind11_FOUND})

add_subdirectory(base)
add_subdirectory(core)
add_subdirectory(factors)
add_subdirectory(planning)
add_subdirectory(plugins)
# Libraries of the programs, tests and benchmarks (static, not installed).
if(OASIS_BUILD_EXAMPLES OR OASIS_BUILD_BENCHMARKS OR OASIS_BUILD_TESTS OR OASIS_BUILD_PYTHON)
  add_subdirectory(support)
  add_subdirectory(imagery)
  add_subdirectory(simulation)
endif()
if(OASIS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(OASIS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(OASIS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(OASIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Package: find_package(oasis CONFIG) gives oasis::base, oasis::snapshot, oasis::factors,
# oasis::core (the Ceres backend), oasis::planning and oasis::plugins (no Ceres needed).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/oasisConfig.cmake.in
  ${PROJECT_BINARY_DIR}/oasisConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/oasis)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/oasisConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/oasisConfig.cmake ${PROJECT_BINARY_DIR}/oasisConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/FindCHOLMOD.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/oasis)
install(EXPORT oasisTargets NAMESPACE oasis:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/oasis)
