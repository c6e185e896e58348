#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "bindings.h"
#include "oasis/core/g2o_io.h"
#include "oasis/core/g2o_pose_graph.h"
#include "oasis/core/pose_graph.h"
#include "oasis/factors/attitude_factor.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/factors/depth_factor.h"
#include "oasis/support/plan_inputs.h"
#include "pose_conversions.h"
#include "snapshot_holder.h"

namespace py = pybind11;

namespace oasis::python {
namespace {

// "none", "huber" or "cauchy" with its scale.
RobustLoss LossOf(const std::string& loss, double scale) {
  if (loss == "none") return RobustLoss::None();
  if (loss == "huber") return RobustLoss::Huber(scale);
  if (loss == "cauchy") return RobustLoss::Cauchy(scale);
  throw py::value_error("loss must be none, huber or cauchy, got '" + loss + "'");
}

template <typename Factor>
int AddFactor(PoseGraph& graph, StatusOr<Factor> factor, const std::vector<NodeId>& nodes, const RobustLoss& loss) {
  return ValueOrThrow(graph.AddFactor(std::make_shared<Factor>(ValueOrThrow(std::move(factor))), nodes, loss));
}

PoseGraph ReadG2o(const std::string& path, const std::string& information) {
  G2oReadOptions options;
  options.information = ValueOrThrow(ParseInformationPolicy(information));
  const G2oGraph g2o = ValueOrThrow(ReadG2oFile(path, options));
  StatusOr<PoseGraph> graph = PoseGraphFromG2o(g2o);
  if (!graph.ok()) ThrowStatus(graph.status().WithContext(path));
  return std::move(graph).value();
}

SolveSummary Optimize(PoseGraph& graph, int max_iterations, double function_tolerance, int num_threads) {
  SolveOptions options;
  options.max_iterations = max_iterations;
  options.function_tolerance = function_tolerance;
  options.num_threads = num_threads;
  return ValueOrThrow(graph.Optimize(options));
}

}  // namespace

void BindBackend(py::module_& m) {
  py::class_<SolveSummary>(m, "SolveSummary", "What PoseGraph.optimize did.")
      .def_readonly("termination", &SolveSummary::termination, "CONVERGENCE, NO_CONVERGENCE or FAILURE")
      .def_readonly("usable", &SolveSummary::usable)
      .def_readonly("num_nodes", &SolveSummary::num_nodes)
      .def_readonly("num_factors", &SolveSummary::num_factors)
      .def_readonly("initial_cost", &SolveSummary::initial_cost)
      .def_readonly("final_cost", &SolveSummary::final_cost)
      .def_readonly("iterations", &SolveSummary::iterations)
      .def_readonly("solve_seconds", &SolveSummary::solve_seconds)
      .def_readonly("total_seconds", &SolveSummary::total_seconds)
      .def("__str__", &SolveSummary::ToString);

  py::class_<PoseGraph>(m, "PoseGraph",
                        "The backend's factor graph over 6-DOF keyframe poses, optimized by Ceres. Information "
                        "matrices are in the tangent order (x, y, z, θx, θy, θz).")
      .def(py::init<>())
      .def("add_node",
           [](PoseGraph& graph, NodeId id, const Pose3& pose, const NodeMetadata& metadata) {
             ThrowIfError(graph.AddNode(id, pose, metadata));
           },
           py::arg("id"), py::arg("pose"), py::arg("metadata") = NodeMetadata{})
      .def("add_relative_pose",
           [](PoseGraph& graph, NodeId a, NodeId b, const Pose3& T_a_b, const Matrix6d& information,
              const std::string& loss, double loss_scale) {
             return ValueOrThrow(graph.AddRelativePose(a, b, T_a_b, information, LossOf(loss, loss_scale)));
           },
           py::arg("a"), py::arg("b"), py::arg("T_a_b"), py::arg("information"), py::arg("loss") = "none",
           py::arg("loss_scale") = 1.0, "Odometry or a loop closure T_a_b; returns the factor's index.")
      .def("add_prior",
           [](PoseGraph& graph, NodeId id, const Pose3& pose, const Matrix6d& information) {
             return ValueOrThrow(graph.AddPrior(id, pose, information));
           },
           py::arg("id"), py::arg("pose"), py::arg("information"))
      .def("add_depth",
           [](PoseGraph& graph, NodeId id, double z, double information) {
             return AddFactor(graph, DepthFactor::Create(z, information), {id}, RobustLoss::None());
           },
           py::arg("id"), py::arg("z"), py::arg("information"), "A depth sensor's world z, information 1/σ².")
      .def("add_attitude",
           [](PoseGraph& graph, NodeId id, double roll, double pitch, const Eigen::Matrix2d& information) {
             return AddFactor(graph, AttitudeFactor::Create(roll, pitch, information), {id}, RobustLoss::None());
           },
           py::arg("id"), py::arg("roll"), py::arg("pitch"), py::arg("information"))
      .def("add_camera_registration",
           [](PoseGraph& graph, NodeId a, NodeId b, double azimuth, double elevation, const Eigen::Vector4d& R_ca_cb,
              const Eigen::Matrix<double, 5, 5>& information, const Pose3& T_v_c, const std::string& loss,
              double loss_scale) {
             CameraRegistrationMeasurement measured;
             measured.azimuth = azimuth;
             measured.elevation = elevation;
             measured.R_ca_cb = QuaternionFromXyzw(R_ca_cb);
             return AddFactor(graph, CameraRegistrationFactor::Create(measured, information, T_v_c), {a, b},
                              LossOf(loss, loss_scale));
           },
           py::arg("a"), py::arg("b"), py::arg("azimuth"), py::arg("elevation"), py::arg("R_ca_cb"),
           py::arg("information"), py::arg("T_v_c"), py::arg("loss") = "none", py::arg("loss_scale") = 1.0,
           "A 5-DOF monocular registration: the baseline's bearing (azimuth, elevation) in camera a and the "
           "relative rotation [qx, qy, qz, qw]; T_v_c the camera's mount on the vehicle.")
      .def("set_fixed", [](PoseGraph& graph, NodeId id, bool fixed) { ThrowIfError(graph.SetFixed(id, fixed)); },
           py::arg("id"), py::arg("fixed") = true)
      .def("set_estimate", [](PoseGraph& graph, NodeId id, const Pose3& pose) { ThrowIfError(graph.SetEstimate(id, pose)); },
           py::arg("id"), py::arg("pose"))
      .def("set_metadata",
           [](PoseGraph& graph, NodeId id, const NodeMetadata& metadata) { ThrowIfError(graph.SetMetadata(id, metadata)); },
           py::arg("id"), py::arg("metadata"))
      .def("has_node", &PoseGraph::HasNode, py::arg("id"))
      .def("estimate", [](const PoseGraph& graph, NodeId id) { return ValueOrThrow(graph.Estimate(id)); }, py::arg("id"))
      .def("metadata", [](const PoseGraph& graph, NodeId id) { return ValueOrThrow(graph.Metadata(id)); }, py::arg("id"))
      .def("is_fixed", &PoseGraph::IsFixed, py::arg("id"))
      .def_property_readonly("node_ids", &PoseGraph::node_ids, "in insertion order (the snapshot's block order)")
      .def_property_readonly("num_nodes", &PoseGraph::num_nodes)
      .def_property_readonly("num_factors", &PoseGraph::num_factors)
      .def_property_readonly("has_gauge", &PoseGraph::has_gauge)
      .def_property_readonly("revision", &PoseGraph::revision)
      .def("cost", [](const PoseGraph& graph) { return ValueOrThrow(graph.Cost()); }, "½ Σ ρ(‖r‖²) at the estimate.")
      .def("optimize", &Optimize, py::arg("max_iterations") = 100, py::arg("function_tolerance") = 1e-6,
           py::arg("num_threads") = 1,
           "Optimizes from the current estimate (Levenberg–Marquardt). RuntimeError without nodes or gauge; a solver "
           "failure is reported in the summary (usable False).")
      .def("take_snapshot", [](const PoseGraph& graph) { return MutableSnapshot(ValueOrThrow(graph.TakeSnapshot())); },
           "Λ = Σ ρ' JᵀJ at the estimate, with means, metadata and gauge: an InformationSnapshot.");

  m.def("read_g2o", &ReadG2o, py::arg("path"), py::arg("information") = "strict",
        "A PoseGraph from a g2o file (VERTEX_SE3:QUAT, EDGE_SE3:QUAT, FIX; the first vertex fixed without a FIX "
        "line). information='repair' repairs edges whose information is not positive definite. Errors name "
        "the line.");
  m.def("write_g2o",
        [](const PoseGraph& graph, const std::string& path) {
          int skipped = 0;
          ThrowIfError(WriteG2oFile(path, PoseGraphToG2o(graph, &skipped)));
          return skipped;
        },
        py::arg("graph"), py::arg("path"),
        "Writes the nodes, fixed nodes and relative-pose factors (whole or not at all); returns the number of "
        "factors g2o cannot hold (camera, depth, attitude, prior), which are left out.");

  // oasis_plan's input files (examples/plan/README.md), read by the same code.
  m.def("read_saliency_csv",
        [](const std::string& path, const std::vector<NodeId>& known_nodes) {
          const std::unordered_set<NodeId> known(known_nodes.begin(), known_nodes.end());
          std::vector<std::pair<NodeId, double>> values;
          for (const plan::SaliencyValue& value : ValueOrThrow(plan::ReadSaliencyFile(path, known))) {
            values.emplace_back(value.node, value.saliency);
          }
          return values;
        },
        py::arg("path"), py::arg("known_nodes"),
        "oasis_plan's saliency CSV (node_id,saliency) as [(node, saliency)]; ValueError names the line (an "
        "unknown or repeated node, a saliency outside [0, 1]), KeyError when the file cannot be opened.");
  m.def("read_lookahead_csv",
        [](const std::string& path, const Pose3& start) {
          return ValueOrThrow(plan::LookaheadPoses(ValueOrThrow(plan::ReadLookaheadFile(path)), start));
        },
        py::arg("path"), py::arg("start"),
        "oasis_plan's look-ahead CSV (x,y,z[,qx,qy,qz,qw]) as poses, a point without rotation taking start's; "
        "ValueError names the line.");
}

}  // namespace oasis::python
