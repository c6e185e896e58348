oasis_add_program(oasis_optimize SOURCES oasis_optimize.cc
  DEPS oasis::core oasis::support gflags glog::glog)
oasis_add_program(oasis_generate_graph SOURCES oasis_generate_graph.cc
  DEPS oasis::core oasis::support gflags glog::glog)
