# oasis_saliency and oasis_register: the visual front end (imagery/) from the command line.
oasis_add_program(oasis_register SOURCES oasis_register.cc
  DEPS oasis::imagery oasis::support gflags glog::glog)
oasis_add_program(oasis_saliency SOURCES oasis_saliency.cc
  DEPS oasis::imagery oasis::support gflags glog::glog)
