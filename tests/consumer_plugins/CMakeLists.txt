# A planner embedded in another SLAM system: links only oasis::plugins from an installed oasis,
# configured with Ceres made unfindable (CMAKE_DISABLE_FIND_PACKAGE_Ceres=ON). Built by the test
# "ConsumerPluginsWithoutCeres".
cmake_minimum_required(VERSION 3.18)
project(oasis_plugins_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(oasis CONFIG REQUIRED COMPONENTS plugins)
add_executable(plugins_consumer main.cc)
target_link_libraries(plugins_consumer PRIVATE oasis::plugins)
