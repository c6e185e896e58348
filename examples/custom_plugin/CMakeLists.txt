# The smallest plugin, as a module for PluginLoader: lib/liboasis_custom_plugin.so.
if(NOT TARGET oasis::plugins)
  return()
endif()
add_library(oasis_custom_plugin MODULE custom_plugin.cc)
target_link_libraries(oasis_custom_plugin PRIVATE oasis::plugins glog::glog)
target_compile_options(oasis_custom_plugin PRIVATE -Wall -Wextra)
