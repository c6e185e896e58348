#include "oasis/core/g2o_io.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "oasis/base/atomic_file.h"
#include "oasis/base/number_text.h"
#include "oasis/factors/whitening.h"

namespace oasis {
namespace {

constexpr std::string_view kVertexTag = "VERTEX_SE3:QUAT";
constexpr std::string_view kEdgeTag = "EDGE_SE3:QUAT";
constexpr std::string_view kFixTag = "FIX";
constexpr int kInformationValues = 21;  // upper triangle of a 6×6 matrix
constexpr int kListedLines = 5;         // lines named in a message or kept in the report
// A quaternion whose squared norm is this close to 1 is kept as stored (normalizing it again
// could change its last bits, breaking exact round trips).
constexpr double kUnitSquaredNormSlack = 1e-14;

constexpr const char* kPoseFields[kPoseAmbientSize] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
constexpr const char* kInformationFields[kInformationValues] = {
    "I11", "I12", "I13", "I14", "I15", "I16", "I22", "I23", "I24", "I25", "I26",
    "I33", "I34", "I35", "I36", "I44", "I45", "I46", "I55", "I56", "I66"};

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits `line` into its whitespace-separated fields.
void Tokenize(std::string_view line, std::vector<std::string_view>* fields) {
  fields->clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !IsSpace(line[i])) ++i;
    if (i > start) fields->push_back(line.substr(start, i - start));
  }
}

// Parses the whole token; returns nullptr on success or what is wrong with it.
const char* ParseNumber(std::string_view token, double* value) {
  const std::optional<double> number = oasis::ParseNumber(token);
  if (!number.has_value()) return "is not a number in the range of double";
  *value = *number;
  return std::isfinite(*value) ? nullptr : "is not finite";
}

const char* ParseWholeId(std::string_view token, NodeId* id) {
  const std::optional<std::int64_t> number = ParseInteger64(token);
  if (!number.has_value()) return "is not an integer id";
  *id = *number;
  return nullptr;
}

// For messages: 6 significant digits.
std::string Format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", value);
  return buffer;
}

std::string IdList(std::initializer_list<NodeId> ids) {
  std::string text;
  for (const NodeId id : ids) text += " " + std::to_string(id);
  return text;
}

// "line N: TAG ids: what".
Status LineError(int line, std::string_view tag, const std::string& ids, const std::string& what) {
  return InvalidArgumentError("line " + std::to_string(line) + ": " + std::string(tag) + ids +
                              ": " + what);
}

// One data line: its tag and the values after it, with the context of its error messages
// (line, tag and the ids parsed so far).
class Record {
 public:
  Record(int line, const std::vector<std::string_view>& fields)
      : line_(line), tag_(fields[0]), values_(fields.data() + 1), size_(fields.size() - 1) {}

  int line() const { return line_; }
  std::string_view tag() const { return tag_; }
  std::size_t size() const { return size_; }

  Status Error(const std::string& what) const { return LineError(line_, tag_, ids_, what); }

  // Parses value `index` as an id named `name`; it then joins the context.
  Status ParseId(std::size_t index, const char* name, NodeId* id) {
    if (const char* problem = ParseWholeId(values_[index], id)) {
      return FieldError(name, index, problem);
    }
    ids_ += IdList({*id});
    return Status::Ok();
  }

  // Parses the leading values named `names` as ids, as far as they are present.
  Status ParseLeadingIds(std::initializer_list<const char*> names, NodeId* ids) {
    std::size_t index = 0;
    for (const char* name : names) {
      if (index >= size_) break;
      OASIS_RETURN_IF_ERROR(ParseId(index, name, &ids[index]));
      ++index;
    }
    return Status::Ok();
  }

  // Parses values [first, first + count) as finite numbers named `names`.
  Status ParseNumbers(std::size_t first, int count, const char* const* names,
                      double* numbers) const {
    for (int i = 0; i < count; ++i) {
      if (const char* problem = ParseNumber(values_[first + i], &numbers[i])) {
        return FieldError(names[i], first + i, problem);
      }
    }
    return Status::Ok();
  }

  Status ExpectValues(std::size_t expected, const char* layout) const {
    if (size_ == expected) return Status::Ok();
    return Error("expected " + std::to_string(expected) + " values (" + layout + "), found " +
                 std::to_string(size_));
  }

 private:
  Status FieldError(const char* name, std::size_t index, const char* problem) const {
    return Error(std::string("field ") + name + ": '" + std::string(values_[index]) + "' " +
                 problem);
  }

  int line_;
  std::string_view tag_;
  const std::string_view* values_;
  std::size_t size_;
  std::string ids_;
};

// Reads [x y z qx qy qz qw] from values [first, first + 7), normalizing the quaternion.
StatusOr<Pose3> ParsePose(const Record& record, std::size_t first, double tolerance) {
  double p[kPoseAmbientSize];
  OASIS_RETURN_IF_ERROR(record.ParseNumbers(first, kPoseAmbientSize, kPoseFields, p));
  const double squared_norm = p[3] * p[3] + p[4] * p[4] + p[5] * p[5] + p[6] * p[6];
  const double norm = std::sqrt(squared_norm);
  if (!(std::abs(norm - 1.0) <= tolerance)) {
    return record.Error("quaternion norm " + Format(norm) + " is not within " + Format(tolerance) +
                        " of 1");
  }
  if (std::abs(squared_norm - 1.0) > kUnitSquaredNormSlack) {
    for (int i = 3; i < kPoseAmbientSize; ++i) p[i] /= norm;
  }
  return Pose3::FromParameters(p);
}

Matrix6d InformationFromUpperTriangle(const double* upper) {
  Matrix6d information;
  int k = 0;
  for (int row = 0; row < 6; ++row) {
    for (int col = row; col < 6; ++col) {
      information(row, col) = information(col, row) = upper[k++];
    }
  }
  return information;
}

// The non-positive-definite information matrices met while reading (kStrict).
struct InformationIssues {
  int count = 0;
  std::vector<int> lines;     // the first kListedLines
  std::string first_message;  // the full message for the first one
};

std::string JoinLines(const std::vector<int>& lines, int total) {
  std::string text;
  for (const int line : lines) text += (text.empty() ? "" : ", ") + std::to_string(line);
  if (total > static_cast<int>(lines.size())) text += ", ...";
  return text;
}

// Parses lines one at a time, then checks what needs the whole file.
class G2oReader {
 public:
  explicit G2oReader(const G2oReadOptions& options) : options_(options) {}

  Status ReadLine(int line, std::string_view text) {
    Tokenize(text, &fields_);
    if (fields_.empty() || fields_[0][0] == '#') return Status::Ok();
    Record record(line, fields_);
    if (record.tag() == kVertexTag) return ParseVertex(record);
    if (record.tag() == kEdgeTag) return ParseEdge(record);
    if (record.tag() == kFixTag) return ParseFix(record);
    return UnknownTag(record);
  }

  StatusOr<G2oGraph> Finish(G2oReadReport* report) {
    if (graph_.vertices.empty() && !graph_.edges.empty()) {
      return InvalidArgumentError(
          "no " + std::string(kVertexTag) + " lines, but " + std::to_string(graph_.edges.size()) +
          " " + std::string(kEdgeTag) + " lines (an initial guess is not built from edges)");
    }
    OASIS_RETURN_IF_ERROR(CheckReferences());
    OASIS_RETURN_IF_ERROR(InformationIssuesError());
    if (report != nullptr) *report = report_;
    return std::move(graph_);
  }

 private:
  Status ParseVertex(Record& record) {
    G2oVertex vertex;
    vertex.line = record.line();
    OASIS_RETURN_IF_ERROR(record.ParseLeadingIds({"id"}, &vertex.id));
    OASIS_RETURN_IF_ERROR(record.ExpectValues(1 + kPoseAmbientSize, "id x y z qx qy qz qw"));
    OASIS_ASSIGN_OR_RETURN(vertex.pose, ParsePose(record, 1, options_.quaternion_norm_tolerance));
    const auto [it, inserted] = vertex_lines_.emplace(vertex.id, vertex.line);
    if (!inserted) {
      return record.Error("vertex id " + std::to_string(vertex.id) +
                          " is already defined on line " + std::to_string(it->second));
    }
    graph_.vertices.push_back(vertex);
    return Status::Ok();
  }

  Status ParseEdge(Record& record) {
    G2oEdge edge;
    edge.line = record.line();
    NodeId ids[2];
    OASIS_RETURN_IF_ERROR(record.ParseLeadingIds({"from", "to"}, ids));
    OASIS_RETURN_IF_ERROR(
        record.ExpectValues(2 + kPoseAmbientSize + kInformationValues,
                            "from to x y z qx qy qz qw and 21 information values I11 I12 ... I66"));
    edge.from = ids[0];
    edge.to = ids[1];
    if (edge.from == edge.to) {
      return record.Error("edge connects vertex " + std::to_string(edge.from) + " to itself");
    }
    OASIS_ASSIGN_OR_RETURN(edge.measurement,
                           ParsePose(record, 2, options_.quaternion_norm_tolerance));
    double upper[kInformationValues];
    OASIS_RETURN_IF_ERROR(
        record.ParseNumbers(2 + kPoseAmbientSize, kInformationValues, kInformationFields, upper));
    edge.information = InformationFromUpperTriangle(upper);
    OASIS_RETURN_IF_ERROR(CheckInformation(record, &edge.information));
    graph_.edges.push_back(edge);
    return Status::Ok();
  }

  Status ParseFix(Record& record) {
    if (record.size() == 0) return record.Error("expected at least one vertex id");
    for (std::size_t i = 0; i < record.size(); ++i) {
      NodeId id = 0;
      OASIS_RETURN_IF_ERROR(record.ParseId(i, "id", &id));
      if (fixed_seen_.insert(id).second) {
        graph_.fixed.push_back(id);
        fix_lines_.push_back(record.line());
      }
    }
    return Status::Ok();
  }

  Status UnknownTag(const Record& record) const {
    if (record.tag() == "VERTEX_SE2" || record.tag() == "EDGE_SE2") {
      return record.Error(
          "2-D graphs are not supported (expected VERTEX_SE3:QUAT, "
          "EDGE_SE3:QUAT or FIX)");
    }
    return record.Error("unknown tag (expected VERTEX_SE3:QUAT, EDGE_SE3:QUAT or FIX)");
  }

  // kStrict: records a non-positive-definite `information`; kRepair: replaces it.
  Status CheckInformation(const Record& record, Matrix6d* information) {
    const auto sqrt_information = SqrtInformation(*information);
    if (sqrt_information.ok()) return Status::Ok();
    if (options_.information == InformationPolicy::kStrict) {
      RecordIssue(record, sqrt_information.status());
      return Status::Ok();
    }
    const Eigen::MatrixXd repaired = NearestPositiveDefinite(*information);
    *information = 0.5 * (repaired + repaired.transpose());
    const auto check = SqrtInformation(*information);
    if (!check.ok()) {
      return NumericalFailureError(
          record.Error("information matrix could not be repaired: " + check.status().message())
              .message());
    }
    ++report_.repaired_information;
    if (report_.repaired_lines.size() < kListedLines) {
      report_.repaired_lines.push_back(record.line());
    }
    return Status::Ok();
  }

  void RecordIssue(const Record& record, const Status& status) {
    if (issues_.count == 0) issues_.first_message = record.Error(status.message()).message();
    ++issues_.count;
    if (issues_.lines.size() < kListedLines) issues_.lines.push_back(record.line());
  }

  Status InformationIssuesError() const {
    if (issues_.count == 0) return Status::Ok();
    return InvalidArgumentError(issues_.first_message + "; " + std::to_string(issues_.count) + " " +
                                std::string(kEdgeTag) +
                                " lines in all have an information matrix that is not positive " +
                                "definite (lines " + JoinLines(issues_.lines, issues_.count) +
                                "); read with --information=repair to replace each by the nearest "
                                "positive-definite matrix");
  }

  // Edges and FIX lines may only name vertices defined somewhere in the file.
  Status CheckReferences() const {
    for (const G2oEdge& edge : graph_.edges) {
      for (const NodeId id : {edge.from, edge.to}) {
        if (vertex_lines_.count(id) == 0) {
          return LineError(edge.line, kEdgeTag, IdList({edge.from, edge.to}), MissingVertex(id));
        }
      }
    }
    for (std::size_t i = 0; i < graph_.fixed.size(); ++i) {
      const NodeId id = graph_.fixed[i];
      if (vertex_lines_.count(id) == 0) {
        return LineError(fix_lines_[i], kFixTag, IdList({id}), MissingVertex(id));
      }
    }
    return Status::Ok();
  }

  static std::string MissingVertex(NodeId id) {
    return "vertex " + std::to_string(id) + " is not defined by any " + std::string(kVertexTag) +
           " line";
  }

  const G2oReadOptions options_;
  G2oGraph graph_;
  G2oReadReport report_;
  InformationIssues issues_;
  std::unordered_map<NodeId, int> vertex_lines_;  // id -> line that defined it
  std::unordered_set<NodeId> fixed_seen_;
  std::vector<int> fix_lines_;            // the line of each graph_.fixed entry
  std::vector<std::string_view> fields_;  // reused across lines
};

// --- Writing ---

void AppendPose(const Pose3& pose, std::string* text) {
  double parameters[kPoseAmbientSize];
  pose.ToParameters(parameters);
  AppendExactNumbers(parameters, kPoseAmbientSize, text);
}

void AppendUpperTriangle(const Matrix6d& information, std::string* text) {
  double upper[kInformationValues];
  int k = 0;
  for (int row = 0; row < 6; ++row) {
    for (int col = row; col < 6; ++col) upper[k++] = information(row, col);
  }
  AppendExactNumbers(upper, kInformationValues, text);
}

bool IsFinite(const Pose3& pose) {
  return pose.translation.allFinite() && pose.rotation.coeffs().allFinite();
}

// A non-finite number would give a file ReadG2o refuses.
Status CheckFinite(const G2oGraph& graph) {
  for (const G2oVertex& vertex : graph.vertices) {
    if (!IsFinite(vertex.pose)) {
      return InvalidArgumentError("vertex " + std::to_string(vertex.id) +
                                  ": pose has a non-finite value");
    }
  }
  for (const G2oEdge& edge : graph.edges) {
    if (!IsFinite(edge.measurement) || !edge.information.allFinite()) {
      return InvalidArgumentError("edge" + IdList({edge.from, edge.to}) +
                                  ": measurement or information has a non-finite value");
    }
  }
  return Status::Ok();
}

}  // namespace

const char* ToString(InformationPolicy policy) {
  switch (policy) {
    case InformationPolicy::kStrict: return "strict";
    case InformationPolicy::kRepair: return "repair";
  }
  return "unknown";
}

StatusOr<InformationPolicy> ParseInformationPolicy(std::string_view text) {
  for (const InformationPolicy policy : {InformationPolicy::kStrict, InformationPolicy::kRepair}) {
    if (text == ToString(policy)) return policy;
  }
  return InvalidArgumentError("unknown information policy '" + std::string(text) +
                              "' (expected strict or repair)");
}

StatusOr<G2oGraph> ReadG2o(std::istream& in, const G2oReadOptions& options, G2oReadReport* report) {
  G2oReader reader(options);
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    OASIS_RETURN_IF_ERROR(reader.ReadLine(++line, text));
  }
  if (in.bad()) return UnavailableError("read error after line " + std::to_string(line));
  return reader.Finish(report);
}

StatusOr<G2oGraph> ReadG2oFile(const std::string& path, const G2oReadOptions& options,
                               G2oReadReport* report) {
  std::ifstream in(path);
  if (!in) return NotFoundError(path + ": cannot open for reading: " + std::strerror(errno));
  auto graph = ReadG2o(in, options, report);
  if (!graph.ok()) return graph.status().WithContext(path);
  return graph;
}

Status WriteG2o(std::ostream& out, const G2oGraph& graph) {
  OASIS_RETURN_IF_ERROR(CheckFinite(graph));
  std::string line;
  for (const G2oVertex& vertex : graph.vertices) {
    line.assign(kVertexTag).append(IdList({vertex.id}));
    AppendPose(vertex.pose, &line);
    out << line << '\n';
  }
  for (const NodeId id : graph.fixed) {
    out << kFixTag << IdList({id}) << '\n';
  }
  for (const G2oEdge& edge : graph.edges) {
    line.assign(kEdgeTag).append(IdList({edge.from, edge.to}));
    AppendPose(edge.measurement, &line);
    AppendUpperTriangle(edge.information, &line);
    out << line << '\n';
  }
  if (!out) return UnavailableError("write error");
  return Status::Ok();
}

Status WriteG2oFile(const std::string& path, const G2oGraph& graph) {
  std::ostringstream text;
  OASIS_RETURN_IF_ERROR(WriteG2o(text, graph).WithContext(path));
  return WriteFileAtomically(path, text.str());
}

}  // namespace oasis
