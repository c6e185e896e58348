# The example programs and the smallest plugin. Their libraries live in support/, imagery/ and
# simulation/.
if(NOT TARGET oasis::core)
  return()
endif()
add_subdirectory(optimize)
add_subdirectory(custom_plugin)
add_subdirectory(imagery)
if(TARGET oasis::plugins)
  add_subdirectory(plan)
  add_subdirectory(survey)
endif()
