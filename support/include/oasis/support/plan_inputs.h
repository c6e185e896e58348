// The input files of oasis_plan and of examples/python/plan_from_g2o.py (examples/plan/README.md
// has the formats).
//
//   saliency CSV    node_id,saliency            one keyframe per line, saliency in [0, 1]
//   look-ahead CSV  x,y,z[,qx,qy,qz,qw]         one pose per line, in the order the robot visits
//
// Both: fields separated by commas (spaces and tabs around a field, and a trailing CR, are
// ignored); blank lines and lines starting with '#' are skipped; the first remaining line is a
// header, and skipped, when none of its fields is a number. A file is read whole or refused:
// errors name the line ("line 7: node 12: saliency '1.5' is not in [0, 1]"), and the Read*File
// functions prefix the path.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "oasis/base/node_id.h"
#include "oasis/base/pose3.h"
#include "oasis/base/status.h"

namespace oasis::plan {

struct SaliencyValue {
  NodeId node = 0;
  double saliency = 0.0;  // in [0, 1]
  int line = 0;           // 1-based line in the file
};

// Refused: a line without exactly two fields, a node id that is not an integer or not in
// `known_nodes`, a node listed twice (the message gives both lines), a saliency that is not a
// number, NaN or outside [0, 1], and a file without any value.
StatusOr<std::vector<SaliencyValue>> ParseSaliencyCsv(
    std::istream& in, const std::unordered_set<NodeId>& known_nodes);
// As ParseSaliencyCsv; NotFound if `path` cannot be opened. Messages start with the path.
StatusOr<std::vector<SaliencyValue>> ReadSaliencyFile(
    const std::string& path, const std::unordered_set<NodeId>& known_nodes);

struct LookaheadPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  // Unit quaternion when the line gives one (normalized; accepted within 1e-3 of unit norm).
  std::optional<Eigen::Quaterniond> rotation;
  int line = 0;
};

// Refused: a line without 3 or 7 fields, a field that is not a finite number, a quaternion whose
// norm is not within 1e-3 of 1, and a file without any pose ("empty look-ahead").
StatusOr<std::vector<LookaheadPoint>> ParseLookaheadCsv(std::istream& in);
// As ParseLookaheadCsv; NotFound if `path` cannot be opened. Messages start with the path.
StatusOr<std::vector<LookaheadPoint>> ReadLookaheadFile(const std::string& path);

// The look-ahead poses, a point without rotation taking `start`'s. InvalidArgument naming the
// line when a pose is within 1 mm of the one before it (the first: of `start`, the current pose):
// consecutive poses make an edge of the roadmap, which needs a length.
StatusOr<std::vector<Pose3>> LookaheadPoses(const std::vector<LookaheadPoint>& points,
                                            const Pose3& start);

// A whole field as a decimal int64, or nullopt.
std::optional<NodeId> ParseNodeId(std::string_view text);

}  // namespace oasis::plan
