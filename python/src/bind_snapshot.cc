#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "bindings.h"
#include "oasis/core/covariance_recovery.h"
#include "oasis/core/snapshot_builder.h"
#include "pose_conversions.h"
#include "snapshot_holder.h"

namespace py = pybind11;

namespace oasis::python {
namespace {

// IndexError unless 0 ≤ i < num_nodes (the C++ accessors check by assert only).
int CheckedIndex(const InformationSnapshot& snapshot, int i) {
  if (i < 0 || i >= snapshot.num_nodes()) {
    throw py::index_error("block index " + std::to_string(i) + " is not in [0, " +
                          std::to_string(snapshot.num_nodes()) + ")");
  }
  return i;
}

// A canonical CSC copy of a scipy.sparse or dense matrix: its index arrays checked in full (the
// conversion to Eigen trusts them) and duplicate entries summed. ValueError (SciPy's) otherwise.
Eigen::SparseMatrix<double> CheckedSparse(const py::object& matrix) {
  const py::module_ sparse = py::module_::import("scipy.sparse");
  py::object csc = sparse.attr("csc_matrix")(matrix, py::arg("dtype") = "float64", py::arg("copy") = true);
  csc.attr("check_format")(py::arg("full_check") = true);
  csc.attr("sum_duplicates")();  // also sorts each column's rows
  return csc.cast<Eigen::SparseMatrix<double>>();
}

}  // namespace

void BindSnapshot(py::module_& m) {
  py::class_<InformationSnapshot, SnapshotHolder>(
      m, "InformationSnapshot",
      "The backend's linearized state, immutable: n nodes in block order with their ids, means and metadata, and "
      "Λ (6n × 6n, scipy.sparse, node i owning rows and columns 6i … 6i+5 in the order x, y, z, θx, θy, θz).")
      .def_property_readonly("revision", &InformationSnapshot::revision)
      .def_property_readonly("num_nodes", &InformationSnapshot::num_nodes)
      .def_property_readonly("dimension", &InformationSnapshot::dimension)
      .def_property_readonly("node_ids", &InformationSnapshot::node_ids)
      .def_property_readonly("has_gauge", &InformationSnapshot::has_gauge)
      .def_property_readonly("fixed_node_indices", &InformationSnapshot::fixed_node_indices)
      .def_property_readonly("information", &InformationSnapshot::information, "Λ as scipy.sparse.csc_matrix")
      .def("index_of", [](const InformationSnapshot& s, NodeId id) { return ValueOrThrow(s.IndexOf(id)); },
           py::arg("id"), "The block index of a node id (KeyError when absent).")
      .def("node_id", [](const InformationSnapshot& s, int i) { return s.node_id(CheckedIndex(s, i)); }, py::arg("i"))
      .def("mean", [](const InformationSnapshot& s, int i) { return s.mean(CheckedIndex(s, i)); }, py::arg("i"))
      .def("metadata", [](const InformationSnapshot& s, int i) { return s.metadata(CheckedIndex(s, i)); }, py::arg("i"))
      .def("is_fixed", [](const InformationSnapshot& s, int i) { return s.is_fixed(CheckedIndex(s, i)); }, py::arg("i"))
      .def("information_block",
           [](const InformationSnapshot& s, int i, int j) {
             return s.InformationBlock(CheckedIndex(s, i), CheckedIndex(s, j));
           },
           py::arg("i"), py::arg("j"), "Λ_ij, 6 × 6, by block index.");

  py::class_<SnapshotBuilder>(
      m, "SnapshotBuilder",
      "Makes an InformationSnapshot from any SLAM system's means and information: add the nodes (their order is "
      "the block order), then Λ block by block (add_information_block) or whole (set_information), or both.")
      .def(py::init<>())
      .def("set_revision", &SnapshotBuilder::set_revision, py::arg("revision"))
      .def("set_has_gauge", &SnapshotBuilder::set_has_gauge, py::arg("has_gauge"),
           "Whether a prior anchors the gauge (a fixed node anchors it too).")
      .def("add_node",
           [](SnapshotBuilder& builder, NodeId id, const Pose3& mean, const NodeMetadata& metadata) {
             ThrowIfError(builder.AddNode(id, mean, metadata));
           },
           py::arg("id"), py::arg("mean"), py::arg("metadata") = NodeMetadata{})
      .def("add_information_block",
           [](SnapshotBuilder& builder, NodeId i, NodeId j, const Matrix6d& block) {
             ThrowIfError(builder.AddInformationBlock(i, j, block));
           },
           py::arg("i"), py::arg("j"), py::arg("block"), "Adds block to Λ_ij and its transpose to Λ_ji (i ≠ j).")
      .def("set_information",
           [](SnapshotBuilder& builder, const py::object& information) {
             ThrowIfError(builder.SetInformation(CheckedSparse(information)));
           },
           py::arg("information"), "The whole Λ (scipy.sparse or dense, 6n × 6n, symmetric), after every node.")
      .def("mark_fixed", [](SnapshotBuilder& builder, NodeId id) { ThrowIfError(builder.MarkFixed(id)); }, py::arg("id"))
      .def_property_readonly("num_nodes", &SnapshotBuilder::num_nodes)
      .def("build", [](const SnapshotBuilder& builder) { return MutableSnapshot(ValueOrThrow(builder.Build())); });

  py::class_<CovarianceRecovery, std::shared_ptr<CovarianceRecovery>>(
      m, "CovarianceRecovery",
      "Marginal covariances of a snapshot's poses by sparse Cholesky (CHOLMOD); a fixed node's are zero.")
      .def(py::init([](const SnapshotHolder& snapshot) {
             return std::make_shared<CovarianceRecovery>(ValueOrThrow(CovarianceRecovery::Create(snapshot)));
           }),
           py::arg("snapshot"), "Factorizes Λ; RuntimeError without a gauge or for a Λ that is not positive definite.")
      .def("marginal", [](const CovarianceRecovery& c, NodeId id) { return ValueOrThrow(c.Marginal(id)); },
           py::arg("id"), "Σ_ii, 6 × 6.")
      .def("block_column", [](const CovarianceRecovery& c, NodeId id) { return ValueOrThrow(c.BlockColumn(id)); },
           py::arg("id"), "Σ_{*i}, 6n × 6.")
      .def("joint_marginal",
           [](const CovarianceRecovery& c, const std::vector<NodeId>& ids) { return ValueOrThrow(c.JointMarginal(ids)); },
           py::arg("ids"), "The 6k × 6k joint covariance of the ids, in their order.")
      .def("cross_covariance",
           [](const CovarianceRecovery& c, const std::vector<NodeId>& rows, const std::vector<NodeId>& columns) {
             return ValueOrThrow(c.CrossCovariance(rows, columns));
           },
           py::arg("rows"), py::arg("columns"), "Σ between two lists of nodes, 6r × 6c.")
      .def("reciprocal_condition_estimate", &CovarianceRecovery::ReciprocalConditionEstimate)
      .def("factor_non_zeros", &CovarianceRecovery::FactorNonZeros)
      .def_property_readonly("snapshot", [](const CovarianceRecovery& c) { return MutableSnapshot(c.snapshot()); });
}

}  // namespace oasis::python
