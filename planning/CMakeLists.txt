# oasis::planning — the active SLAM planner: saliency GP, link model, RRG, candidate evaluation.
# Eigen, the snapshot and the factors' Eigen-only models; no Ceres header.
file(GLOB OASIS_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)

# The evaluator's kernels (src/dense_kernels.h): a baseline build, and on x86-64 an AVX2+FMA build
# chosen at run time. Both fuse multiply-adds only where the source says so.
set(OASIS_KERNEL_AVX2 ${CMAKE_CURRENT_SOURCE_DIR}/src/dense_kernels_avx2.cc)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma" OASIS_COMPILER_HAS_AVX2)
if(OASIS_COMPILER_HAS_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(OASIS_HAVE_AVX2_KERNELS 1)
  set_source_files_properties(${OASIS_KERNEL_AVX2} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
else()
  set(OASIS_HAVE_AVX2_KERNELS 0)
  list(REMOVE_ITEM OASIS_PLANNING_SOURCES ${OASIS_KERNEL_AVX2})
endif()
set_property(SOURCE ${OASIS_KERNEL_AVX2} ${CMAKE_CURRENT_SOURCE_DIR}/src/dense_kernels_baseline.cc
  APPEND PROPERTY COMPILE_OPTIONS "-O3;-ffp-contract=off")
# (The baseline's four-double vectors never cross a call: nothing of the AVX ABI to warn about.)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/dense_kernels_baseline.cc
  APPEND PROPERTY COMPILE_OPTIONS "-Wno-psabi")
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/dense_kernels.cc
  APPEND PROPERTY COMPILE_DEFINITIONS OASIS_HAVE_AVX2_KERNELS=${OASIS_HAVE_AVX2_KERNELS})
if(OASIS_PLANNING_SOURCES)
  oasis_add_library(NAME planning INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
    SOURCES ${OASIS_PLANNING_SOURCES}
    PUBLIC_DEPS oasis::snapshot oasis::factors
    PRIVATE_DEPS CHOLMOD::CHOLMOD)
  target_include_directories(oasis_planning PRIVATE ${OASIS_CORE_INTERNAL_INCLUDE_DIR})
endif()
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
