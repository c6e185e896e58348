# libFuzzer targets for the two text readers oasis takes from users: the g2o reader and the
# scenario-file reader. A project of its own, built with clang by scripts/fuzz (not part of the
# main build): it compiles just the readers' sources, instrumented, with AddressSanitizer and
# UndefinedBehaviorSanitizer. The corpus in corpus/ is replayed by the unit tests
# (tests/survey/fuzz_corpus_test.cc) in every build.
cmake_minimum_required(VERSION 3.16)
project(oasis_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 REQUIRED NO_MODULE)

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(SANITIZE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
file(GLOB BASE_SOURCES ${ROOT}/core/src/base/*.cc)

function(oasis_fuzzer name)
  add_executable(${name} ${ARGN} ${BASE_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${ROOT}/core/include ${ROOT}/factors/include
    ${ROOT}/examples/survey/include)
  target_link_libraries(${name} PRIVATE Eigen3::Eigen)
  target_compile_options(${name} PRIVATE ${SANITIZE})
  target_link_options(${name} PRIVATE ${SANITIZE})
endfunction()

oasis_fuzzer(fuzz_g2o_reader g2o_reader_fuzz.cc ${ROOT}/core/src/g2o_io.cc
  ${ROOT}/factors/src/whitening.cc)
oasis_fuzzer(fuzz_scenario_file scenario_file_fuzz.cc ${ROOT}/examples/survey/src/scenario.cc
  ${ROOT}/examples/survey/src/scenario_file.cc)
