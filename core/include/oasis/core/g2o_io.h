// Reading and writing 3-D pose graphs in the g2o text format, as plain data (the glue to a
// PoseGraph lives elsewhere). Format and conventions: docs/conventions.md, section "g2o files".
//
//   VERTEX_SE3:QUAT id x y z qx qy qz qw
//   EDGE_SE3:QUAT from to x y z qx qy qz qw I11 I12 I13 I14 I15 I16 I22 ... I66
//   FIX id [id ...]
//
// The information is the upper triangle of the 6×6 matrix, row by row, in (translation, rotation)
// order. Blank lines and lines whose first field starts with '#' are skipped; fields are separated
// by spaces or tabs, and trailing whitespace (including a CR) is ignored.
//
// A file is read whole or refused: every error names the line, the tag, the ids when known, and
// the offending field and value, e.g.
//   "line 118: EDGE_SE3:QUAT 7 9: field qw: 'abc' is not a number"
// and no graph is returned. Refused are: unknown tags (2-D graphs are not supported), too few or
// too many fields, non-numbers, NaN/inf, non-integer ids, a duplicate vertex id, an edge or FIX
// naming a vertex no VERTEX_SE3:QUAT line defines (edges may precede their vertices), an edge from
// a vertex to itself (it constrains nothing and Ceres refuses such a residual), a quaternion
// whose norm is not within tolerance of 1, an information matrix that is not positive definite
// (in strict mode; see InformationPolicy), and edges without any vertex (no initial guess is
// built). An empty file (no vertices, no edges) gives an empty graph.
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "oasis/base/node_id.h"
#include "oasis/base/pose3.h"
#include "oasis/base/status.h"

namespace oasis {

struct G2oVertex {
  NodeId id = 0;
  Pose3 pose;    // T_w_v; the quaternion is unit norm
  int line = 0;  // 1-based line in the file it was read from (0 if not read from a file)
};

struct G2oEdge {
  NodeId from = 0;
  NodeId to = 0;
  Pose3 measurement;                            // T_from_to; the quaternion is unit norm
  Matrix6d information = Matrix6d::Identity();  // symmetric positive definite after reading
  int line = 0;
};

// Vertices, edges and FIX ids in file order (each FIX id once, at its first appearance).
struct G2oGraph {
  std::vector<G2oVertex> vertices;
  std::vector<G2oEdge> edges;
  std::vector<NodeId> fixed;
};

// What to do with an edge whose information matrix is not positive definite (such as 5021 edges
// of the public cubicle.g2o).
enum class InformationPolicy {
  kStrict,  // refuse the file, naming the offending lines and their count
  kRepair,  // replace each by NearestPositiveDefinite (whitening.h) and count it in the report
};

const char* ToString(InformationPolicy policy);  // "strict" or "repair"
// Parses "strict" or "repair" (as given to --information=...).
StatusOr<InformationPolicy> ParseInformationPolicy(std::string_view text);

struct G2oReadOptions {
  InformationPolicy information = InformationPolicy::kStrict;
  // A quaternion is accepted when | ‖q‖ − 1 | ≤ this and is then normalized (unless it is unit
  // to rounding already, so that reading what WriteG2o wrote gives the same bits). Datasets
  // written with 6 significant digits are off by up to ~2e-6; larger errors mean a corrupt file.
  double quaternion_norm_tolerance = 1e-3;
};

// Filled on success only.
struct G2oReadReport {
  int repaired_information = 0;     // edges whose information was repaired (kRepair)
  std::vector<int> repaired_lines;  // the first few of their line numbers (at most 5)
};

// Reads a whole g2o file; nothing is returned unless every line is valid. Errors: kInvalidArgument
// for the content, kNumericalFailure if a repair fails, kUnavailable for a stream read error.
StatusOr<G2oGraph> ReadG2o(std::istream& in, const G2oReadOptions& options = {},
                           G2oReadReport* report = nullptr);
// As ReadG2o; kNotFound if `path` cannot be opened. Messages start with the path.
StatusOr<G2oGraph> ReadG2oFile(const std::string& path, const G2oReadOptions& options = {},
                               G2oReadReport* report = nullptr);

// Writes vertices, then one FIX line per fixed id, then edges, every number in the shortest form
// that reads back as exactly the same double (so read → write → read is exact). Refuses a graph
// with a non-finite number before writing anything.
Status WriteG2o(std::ostream& out, const G2oGraph& graph);
// As WriteG2o, atomically (WriteFileAtomically, atomic_file.h): `path` gets the whole file or is
// left as it was. Messages start with the path.
Status WriteG2oFile(const std::string& path, const G2oGraph& graph);

}  // namespace oasis
