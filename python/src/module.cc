#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(oasis, m) {
  m.doc() =
      "oasis: opportunistic active SLAM for inspection surveys. A thin binding of the C++ library: the "
      "pose-graph backend (PoseGraph, read_g2o, write_g2o), the linearized information snapshot "
      "(SnapshotBuilder, InformationSnapshot, CovarianceRecovery), the active SLAM planner through the "
      "plugin registry and host (ActiveSlamSettings, PluginRegistry, PluginHost, ActiveSlamPlugin, "
      "PlanResult) and the survey simulator (run_survey). Errors of the library raise ValueError "
      "(invalid argument), KeyError (not found) or RuntimeError, with the library's message.";
  oasis::python::BindBase(m);
  oasis::python::BindBackend(m);
  oasis::python::BindSnapshot(m);
  oasis::python::BindPlanner(m);
  oasis::python::BindSimulator(m);
}
