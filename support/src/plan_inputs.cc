#include "oasis/support/plan_inputs.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <sstream>
#include <unordered_map>

#include "oasis/base/number_text.h"

namespace oasis::plan {
namespace {

constexpr double kQuaternionNormTolerance = 1e-3;
constexpr double kMinimumStep = 1e-3;  // metres between consecutive look-ahead poses

std::string_view Trim(std::string_view text) {
  const size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const size_t end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const size_t length = comma == std::string_view::npos ? comma : comma - start;
    fields.push_back(Trim(line.substr(start, length)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// One content line of a CSV file: its fields and 1-based line number.
struct CsvRow {
  std::vector<std::string_view> fields;
  int line = 0;
};

// Calls `row` for every content line (not blank, not a comment, not the header). Stops at the
// first error it returns. Unavailable for a stream read error.
template <typename RowFunction>
Status ForEachRow(std::istream& in, RowFunction row) {
  std::string text;
  int line = 0;
  bool first = true;
  while (std::getline(in, text)) {
    ++line;
    const std::string_view content = Trim(text);
    if (content.empty() || content.front() == '#') continue;
    CsvRow parsed{SplitFields(content), line};
    if (first) {
      first = false;
      bool any_number = false;
      for (std::string_view field : parsed.fields) any_number |= ParseNumber(field).has_value();
      if (!any_number) continue;  // the header
    }
    OASIS_RETURN_IF_ERROR(row(parsed));
  }
  if (in.bad()) return UnavailableError("read error after line " + std::to_string(line));
  return Status::Ok();
}

std::string LinePrefix(int line) { return "line " + std::to_string(line) + ": "; }

}  // namespace

std::optional<NodeId> ParseNodeId(std::string_view text) { return ParseInteger64(text); }

StatusOr<std::vector<SaliencyValue>> ParseSaliencyCsv(
    std::istream& in, const std::unordered_set<NodeId>& known_nodes) {
  std::vector<SaliencyValue> values;
  std::unordered_map<NodeId, int> first_line;
  const Status status = ForEachRow(in, [&](const CsvRow& row) -> Status {
    const std::string prefix = LinePrefix(row.line);
    if (row.fields.size() != 2) {
      return InvalidArgumentError(prefix + "expected 'node_id,saliency' (2 fields), got " +
                                  std::to_string(row.fields.size()) + " fields");
    }
    const std::optional<NodeId> node = ParseNodeId(row.fields[0]);
    if (!node.has_value()) {
      return InvalidArgumentError(prefix + "node id '" + std::string(row.fields[0]) +
                                  "' is not an integer");
    }
    const std::string node_text = "node " + std::to_string(*node);
    if (known_nodes.count(*node) == 0) {
      return InvalidArgumentError(prefix + node_text + " is not a vertex of the graph");
    }
    const std::optional<double> saliency = ParseNumber(row.fields[1]);
    if (!saliency.has_value()) {
      return InvalidArgumentError(prefix + node_text + ": saliency '" +
                                  std::string(row.fields[1]) + "' is not a number");
    }
    if (!(*saliency >= 0.0 && *saliency <= 1.0)) {  // NaN fails too
      return InvalidArgumentError(prefix + node_text + ": saliency '" +
                                  std::string(row.fields[1]) + "' is not in [0, 1]");
    }
    const auto [it, inserted] = first_line.emplace(*node, row.line);
    if (!inserted) {
      return InvalidArgumentError(prefix + node_text + " is listed twice (first on line " +
                                  std::to_string(it->second) + ")");
    }
    values.push_back({*node, *saliency, row.line});
    return Status::Ok();
  });
  if (!status.ok()) return status;
  if (values.empty()) {
    return InvalidArgumentError(
        "no saliency values: every line is blank, a comment or the header");
  }
  return values;
}

StatusOr<std::vector<SaliencyValue>> ReadSaliencyFile(
    const std::string& path, const std::unordered_set<NodeId>& known_nodes) {
  std::ifstream in(path);
  if (!in) return NotFoundError(path + ": cannot open the saliency file");
  auto values = ParseSaliencyCsv(in, known_nodes);
  if (!values.ok()) return values.status().WithContext(path);
  return values;
}

StatusOr<std::vector<LookaheadPoint>> ParseLookaheadCsv(std::istream& in) {
  static const char* const kNames[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
  std::vector<LookaheadPoint> points;
  const Status status = ForEachRow(in, [&](const CsvRow& row) -> Status {
    const std::string prefix = LinePrefix(row.line);
    if (row.fields.size() != 3 && row.fields.size() != 7) {
      return InvalidArgumentError(prefix +
                                  "expected x,y,z or x,y,z,qx,qy,qz,qw (3 or 7 fields), got " +
                                  std::to_string(row.fields.size()) + " fields");
    }
    double numbers[7];
    for (size_t k = 0; k < row.fields.size(); ++k) {
      const std::optional<double> value = ParseNumber(row.fields[k]);
      if (!value.has_value() || !std::isfinite(*value)) {
        return InvalidArgumentError(prefix + "field " + kNames[k] + ": '" +
                                    std::string(row.fields[k]) + "' is not a finite number");
      }
      numbers[k] = *value;
    }
    LookaheadPoint point;
    point.position = Eigen::Vector3d(numbers[0], numbers[1], numbers[2]);
    point.line = row.line;
    if (row.fields.size() == 7) {
      const Eigen::Quaterniond q(numbers[6], numbers[3], numbers[4], numbers[5]);
      if (!(std::abs(q.norm() - 1.0) <= kQuaternionNormTolerance)) {
        std::ostringstream message;
        message << prefix << "quaternion (" << numbers[3] << ", " << numbers[4] << ", "
                << numbers[5] << ", " << numbers[6] << ") has norm " << q.norm()
                << ", not 1 (within " << kQuaternionNormTolerance << ")";
        return InvalidArgumentError(message.str());
      }
      point.rotation = q.normalized();
    }
    points.push_back(point);
    return Status::Ok();
  });
  if (!status.ok()) return status;
  if (points.empty()) {
    return InvalidArgumentError(
        "empty look-ahead: no pose (every line is blank, a comment or the header)");
  }
  return points;
}

StatusOr<std::vector<LookaheadPoint>> ReadLookaheadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return NotFoundError(path + ": cannot open the look-ahead file");
  auto points = ParseLookaheadCsv(in);
  if (!points.ok()) return points.status().WithContext(path);
  return points;
}

StatusOr<std::vector<Pose3>> LookaheadPoses(const std::vector<LookaheadPoint>& points,
                                            const Pose3& start) {
  if (points.empty()) return InvalidArgumentError("empty look-ahead: no pose");
  std::vector<Pose3> poses;
  poses.reserve(points.size());  // `previous` points into it
  const Pose3* previous = &start;
  for (const LookaheadPoint& point : points) {
    if ((point.position - previous->translation).norm() < kMinimumStep) {
      return InvalidArgumentError(
          LinePrefix(point.line) +
          (poses.empty() ? "the first look-ahead pose is within 1 mm of the current pose"
                         : "look-ahead pose is within 1 mm of the one before it"));
    }
    poses.emplace_back(point.position, point.rotation.value_or(start.rotation));
    previous = &poses.back();
  }
  return poses;
}

}  // namespace oasis::plan
