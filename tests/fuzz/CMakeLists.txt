# libFuzzer targets for the two text readers oasis takes from users: the g2o reader and the
# scenario-file reader. A project of its own, built with clang by scripts/fuzz (not part of the
# main build): it builds the oasis libraries the readers need from the source tree, instrumented
# with the fuzzer's coverage, AddressSanitizer and UndefinedBehaviorSanitizer. The corpus in
# corpus/ is replayed by the unit tests (tests/survey/fuzz_corpus_test.cc) in every build.
cmake_minimum_required(VERSION 3.18)
project(oasis_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -g -O1)
add_link_options(-fsanitize=address,undefined)
set(BUILD_SHARED_LIBS OFF CACHE BOOL "" FORCE)
foreach(part TESTS BENCHMARKS EXAMPLES)
  set(OASIS_BUILD_${part} OFF CACHE BOOL "" FORCE)
endforeach()
add_subdirectory(${ROOT} oasis EXCLUDE_FROM_ALL)
find_package(glog REQUIRED)

function(oasis_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# Both include reader_checks.h, which checks either reader's result: the scenario reader's two
# sources come without the rest of the simulator.
set(SCENARIO_SOURCES ${ROOT}/simulation/survey/src/scenario.cc ${ROOT}/simulation/survey/src/scenario_file.cc)
oasis_fuzzer(fuzz_g2o_reader SOURCES g2o_reader_fuzz.cc ${SCENARIO_SOURCES}
  LIBRARIES oasis::core oasis::plugins glog::glog)
oasis_fuzzer(fuzz_scenario_file SOURCES scenario_file_fuzz.cc ${SCENARIO_SOURCES}
  LIBRARIES oasis::plugins glog::glog)
foreach(fuzzer fuzz_g2o_reader fuzz_scenario_file)
  target_include_directories(${fuzzer} PRIVATE ${ROOT}/simulation/survey/include)
endforeach()
