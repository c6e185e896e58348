// The parts of the module `oasis`, each binding one layer in the C++ names (module.cc calls them
// in dependency order). Rotations cross as [qx, qy, qz, qw] (g2o's order), vectors and matrices
// as NumPy arrays, Λ as scipy.sparse. The GIL stays held in every call into a graph, a host or a
// plugin: they are not thread-safe, so Python threads must not run in them at once (only
// run_survey and run_comparison, which share nothing with Python, release it).
#pragma once

#include <pybind11/pybind11.h>

namespace oasis::python {

void BindBase(pybind11::module_& m);       // Pose3, NodeMetadata, utility
void BindBackend(pybind11::module_& m);    // PoseGraph, SolveSummary, read_g2o, write_g2o
void BindSnapshot(pybind11::module_& m);   // SnapshotBuilder, InformationSnapshot, CovarianceRecovery
void BindPlanner(pybind11::module_& m);    // ActiveSlamSettings, plugins, PlanResult
void BindSimulator(pybind11::module_& m);  // run_survey, builtin_scenarios

}  // namespace oasis::python
