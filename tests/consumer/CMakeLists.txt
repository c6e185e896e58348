# A project that uses an installed oasis through find_package(oasis CONFIG): built by the test
# "ConsumerProject" against a fresh `cmake --install` of this build.
cmake_minimum_required(VERSION 3.18)
project(oasis_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(oasis CONFIG REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE oasis::core)
