# Benchmarks: programs that measure and print (never timed assertions). Run with
# OPENBLAS_NUM_THREADS=1, as scripts/bench_* do.
if(TARGET oasis::core)
  oasis_add_program(bench_backend NO_INSTALL
    SOURCES backend/bench_backend.cc backend/ceres_example_formulation.cc
    DEPS oasis::core oasis::support Ceres::ceres gflags glog::glog)
  target_compile_definitions(bench_backend PRIVATE OASIS_SHARED_DATA_DIR="${OASIS_SHARED_DATA_DIR}")
endif()
# The evaluator's kernels, with Google Benchmark.
find_package(benchmark QUIET)
if(TARGET oasis::planning AND TARGET benchmark::benchmark)
  oasis_add_program(bench_kernels NO_INSTALL SOURCES planning/bench_kernels.cc
    DEPS oasis::planning benchmark::benchmark)
  target_include_directories(bench_kernels PRIVATE ${PROJECT_SOURCE_DIR}/planning/src)
endif()
if(TARGET oasis::plugins)
  oasis_add_program(bench_candidate_eval NO_INSTALL
    SOURCES planning/bench_candidate_eval.cc
    DEPS oasis::planning oasis::plugins oasis::core oasis::support gflags glog::glog)
endif()
if(TARGET oasis::survey)
  oasis_add_program(bench_planning_event NO_INSTALL
    SOURCES planning/bench_planning_event.cc
    DEPS oasis::survey oasis::support gflags glog::glog)
  oasis_add_program(bench_stale_linearization NO_INSTALL
    SOURCES planning/bench_stale_linearization.cc
    DEPS oasis::survey oasis::core oasis::support gflags glog::glog)
  oasis_add_program(bench_false_registrations NO_INSTALL
    SOURCES survey/bench_false_registrations.cc
    DEPS oasis::survey oasis::support gflags glog::glog)
endif()
if(TARGET oasis::rendered_survey)
  oasis_add_program(bench_predictions NO_INSTALL
    SOURCES survey/bench_predictions.cc
    DEPS oasis::rendered_survey oasis::survey oasis::support gflags glog::glog)
  oasis_add_program(bench_tradeoff NO_INSTALL
    SOURCES survey/bench_tradeoff.cc survey/tradeoff_sweep.cc survey/tradeoff_report.cc
    DEPS oasis::rendered_survey oasis::survey oasis::support gflags glog::glog)
  oasis_add_program(bench_imagery NO_INSTALL
    SOURCES imagery/bench_imagery.cc
    DEPS oasis::rendered_survey oasis::support gflags glog::glog)
endif()
