#include <pybind11/eigen.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "bindings.h"
#include "oasis/base/pose3.h"
#include "oasis/core/information_snapshot.h"
#include "oasis/planning/path_evaluator.h"
#include "pose_conversions.h"

namespace py = pybind11;

namespace oasis::python {

void BindBase(py::module_& m) {
  py::class_<Pose3>(m, "Pose3",
                    "A rigid-body pose T = (p, R) in SE(3), x_parent = R x + p. The rotation is a unit "
                    "quaternion [qx, qy, qz, qw]. Tangent δ = (δp, δθ), world frame: T ⊞ δ = (p + δp, "
                    "Exp(δθ) R) (docs/conventions.md).")
      .def(py::init([](const Eigen::Vector3d& translation, const Eigen::Vector4d& rotation) {
             return CheckedPose(translation, rotation, "Pose3");
           }),
           py::arg("translation") = Eigen::Vector3d::Zero(),
           py::arg("rotation") = Eigen::Vector4d(0.0, 0.0, 0.0, 1.0),
           "ValueError unless the translation is finite and the quaternion unit (within 1e-6).")
      .def_static("identity", &Pose3::Identity)
      .def_static("from_parameters", [](const Eigen::Matrix<double, 7, 1>& parameters) {
            return CheckedPose(parameters.head<3>(), parameters.tail<4>(), "Pose3.from_parameters");
          }, py::arg("parameters"), "From [x, y, z, qx, qy, qz, qw].")
      .def("to_parameters", [](const Pose3& pose) {
            Eigen::Matrix<double, 7, 1> parameters;
            pose.ToParameters(parameters.data());
            return parameters;
          }, "[x, y, z, qx, qy, qz, qw].")
      .def_property_readonly("translation", [](const Pose3& pose) { return pose.translation; })
      .def_property_readonly("rotation", [](const Pose3& pose) { return QuaternionXyzw(pose.rotation); },
                             "[qx, qy, qz, qw]")
      .def("rotation_matrix", &Pose3::rotation_matrix)
      .def("inverse", &Pose3::Inverse)
      .def("__mul__", [](const Pose3& a, const Pose3& b) { return a * b; }, py::is_operator(),
           "Composition T_a_b * T_b_c = T_a_c.")
      .def("transform_point", [](const Pose3& pose, const Eigen::Vector3d& point) { return Eigen::Vector3d(pose * point); },
           py::arg("point"), "R x + p.")
      .def("plus", &Pose3::Plus, py::arg("delta"), "T ⊞ δ, δ = (δp, δθ).")
      .def("minus", &Pose3::Minus, py::arg("x"), "T ⊟ x = (p − p_x, Log(R R_xᵀ)).")
      .def("__repr__", [](const Pose3& pose) {
        std::ostringstream out;
        out.precision(17);
        out << "Pose3(translation=[" << pose.translation.x() << ", " << pose.translation.y() << ", "
            << pose.translation.z() << "], rotation=[" << pose.rotation.x() << ", " << pose.rotation.y() << ", "
            << pose.rotation.z() << ", " << pose.rotation.w() << "])";
        return out.str();
      });

  py::class_<NodeMetadata>(m, "NodeMetadata", "What the planner needs of a keyframe besides its pose.")
      .def(py::init([](double time, double local_saliency) {
             NodeMetadata metadata;
             metadata.time = time;
             metadata.local_saliency = local_saliency;
             return metadata;
           }),
           py::arg("time") = std::nan(""), py::arg("local_saliency") = std::nan(""))
      .def_readwrite("time", &NodeMetadata::time, "capture time, s; NaN when unknown")
      .def_readwrite("local_saliency", &NodeMetadata::local_saliency, "S_L in [0, 1]; NaN when unknown");

  m.def("utility", [](const Matrix6d& covariance, const std::string& criterion) {
          return Utility(covariance, ValueOrThrow(ParseUtilityCriterion(criterion)));
        },
        py::arg("covariance"), py::arg("criterion") = "det",
        "U of a 6×6 pose covariance: det(Σ)^(1/6) ('det') or trace(Σ)/6 ('trace').");
}

}  // namespace oasis::python
