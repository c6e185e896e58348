# oasis_survey and oasis_compare: simulated surveys (simulation/) from the command line.
oasis_add_program(oasis_survey SOURCES oasis_survey.cc DEPS oasis::survey oasis::rendered_survey gflags glog::glog)
oasis_add_program(oasis_compare SOURCES oasis_compare.cc DEPS oasis::survey oasis::rendered_survey gflags glog::glog)
