# oasis::plugins — the plugin API (interface, registry, shared-library loader, host) and the
# built-in active SLAM plugin.
file(GLOB OASIS_PLUGINS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
if(OASIS_PLUGINS_SOURCES)
  oasis_add_library(NAME plugins INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
    SOURCES ${OASIS_PLUGINS_SOURCES}
    PUBLIC_DEPS oasis::snapshot ${CMAKE_DL_LIBS}
    PRIVATE_DEPS glog::glog)
  if(TARGET oasis::planning)
    target_link_libraries(oasis_plugins PUBLIC oasis::planning)
  endif()
endif()
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The active SLAM plugin, also as a loadable module.
if(TARGET oasis_plugins)
  add_library(oasis_active_slam_plugin MODULE active_slam/active_slam_module.cc)
  target_link_libraries(oasis_active_slam_plugin PRIVATE oasis::plugins)
  target_compile_options(oasis_active_slam_plugin PRIVATE -Wall -Wextra)
  set_target_properties(oasis_active_slam_plugin PROPERTIES INSTALL_RPATH "$ORIGIN/..")
  install(TARGETS oasis_active_slam_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/oasis)
endif()
