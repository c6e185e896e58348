# oasis_plan: one planning event on a snapshot made from a g2o file and per-node saliency.
oasis_add_program(oasis_plan SOURCES oasis_plan.cc settings_flags.cc
  DEPS oasis::core oasis::planning oasis::plugins oasis::support gflags glog::glog)
target_include_directories(oasis_plan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
