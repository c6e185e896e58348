# oasis::support — what the example programs and benchmarks share: list flags, JSON output, the
# lawnmower pose graphs they generate (static, not installed).
if(NOT TARGET oasis::core)
  return()
endif()
find_package(nlohmann_json 3.9 REQUIRED)
file(GLOB OASIS_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(oasis_support STATIC ${OASIS_SUPPORT_SOURCES})
add_library(oasis::support ALIAS oasis_support)
target_include_directories(oasis_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oasis_support PUBLIC oasis::core nlohmann_json::nlohmann_json gflags
  PRIVATE glog::glog)
target_compile_options(oasis_support PRIVATE -Wall -Wextra)

