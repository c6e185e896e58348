#include "oasis/core/g2o_io.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "oasis/factors/whitening.h"
#include "testing/numeric_jacobian.h"
#include "testing/shared_data.h"

namespace oasis {
namespace {

namespace fs = std::filesystem;

const char kVertex0[] = "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1\n";
const char kVertex1[] = "VERTEX_SE3:QUAT 1 1 0 0 0 0 0 1\n";
const char kIdentityInformation[] = "1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1";
// Indefinite: I11 = -1, smallest eigenvalue -1.
const char kIndefiniteInformation[] = "-1 0 0 0 0 0 1 0 0 0 0 1 0 0 0 1 0 0 1 0 1";

std::string Edge(const std::string& ids, const std::string& information = kIdentityInformation) {
  return "EDGE_SE3:QUAT " + ids + " 1 0 0 0 0 0 1 " + information + "\n";
}

StatusOr<G2oGraph> Read(const std::string& text,
                        InformationPolicy policy = InformationPolicy::kStrict,
                        G2oReadReport* report = nullptr) {
  std::istringstream in(text);
  G2oReadOptions options;
  options.information = policy;
  return ReadG2o(in, options, report);
}

std::string Write(const G2oGraph& graph) {
  std::ostringstream out;
  EXPECT_TRUE(WriteG2o(out, graph).ok());
  return out.str();
}

void ExpectSameNumbers(const G2oGraph& a, const G2oGraph& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.edges.size(), b.edges.size());
  EXPECT_EQ(a.fixed, b.fixed);
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i].id, b.vertices[i].id);
    EXPECT_EQ(a.vertices[i].pose.translation, b.vertices[i].pose.translation) << "vertex " << i;
    EXPECT_EQ(a.vertices[i].pose.rotation.coeffs(), b.vertices[i].pose.rotation.coeffs())
        << "vertex " << i;
  }
  for (std::size_t i = 0; i < a.edges.size(); ++i) {
    EXPECT_EQ(a.edges[i].from, b.edges[i].from);
    EXPECT_EQ(a.edges[i].to, b.edges[i].to);
    EXPECT_EQ(a.edges[i].measurement.translation, b.edges[i].measurement.translation);
    EXPECT_EQ(a.edges[i].measurement.rotation.coeffs(), b.edges[i].measurement.rotation.coeffs());
    EXPECT_EQ(a.edges[i].information, b.edges[i].information) << "edge " << i;
  }
}

// A unique path in the test temporary folder, removed (with its ".tmp*" siblings) beforehand.
std::string TempPath(const std::string& name) {
  const fs::path path = fs::path(::testing::TempDir()) / ("oasis_g2o_io_test_" + name);
  fs::remove(path);
  return path.string();
}

// Whether any file named `path` or starting with "<path>.tmp" exists.
bool AnyFileFor(const std::string& path) {
  const fs::path p(path);
  if (!fs::exists(p.parent_path())) return false;
  for (const auto& entry : fs::directory_iterator(p.parent_path())) {
    const std::string name = entry.path().filename().string();
    if (name == p.filename().string() || name.rfind(p.filename().string() + ".tmp", 0) == 0) {
      return true;
    }
  }
  return false;
}

TEST(G2oIoTest, ReadsVerticesEdgesAndFix) {
  const std::string text =
      "# a comment\n"
      "\n"
      "VERTEX_SE3:QUAT 0 1 2 3 0 0 0 1   \n"
      "VERTEX_SE3:QUAT\t-5\t4 5 6 0 0 1 0\r\n"
      "FIX 0\n"
      "EDGE_SE3:QUAT 0 -5 1 2 3 0 0 0 1 "
      "11 12 13 14 15 16 22 23 24 25 26 33 34 35 36 44 45 46 55 56 66 \n";
  const auto graph = Read(text);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  ASSERT_EQ(graph->vertices.size(), 2u);
  EXPECT_EQ(graph->vertices[1].id, -5);
  EXPECT_EQ(graph->vertices[1].line, 4);
  EXPECT_EQ(graph->vertices[1].pose.translation, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(graph->vertices[1].pose.rotation.coeffs(), Eigen::Vector4d(0, 0, 1, 0));
  EXPECT_EQ(graph->fixed, std::vector<NodeId>{0});
  ASSERT_EQ(graph->edges.size(), 1u);
  const G2oEdge& edge = graph->edges[0];
  EXPECT_EQ(edge.from, 0);
  EXPECT_EQ(edge.to, -5);
  EXPECT_EQ(edge.line, 6);
  for (int row = 0; row < 6; ++row) {
    for (int col = 0; col < 6; ++col) {
      const int upper = 10 * (std::min(row, col) + 1) + std::max(row, col) + 1;
      EXPECT_EQ(edge.information(row, col), upper) << row << "," << col;
    }
  }
}

TEST(G2oIoTest, EmptyInputGivesEmptyGraph) {
  const auto graph = Read("# nothing\n\n");
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_TRUE(graph->vertices.empty());
  EXPECT_TRUE(graph->edges.empty());
}

TEST(G2oIoTest, EdgeMayPrecedeItsVertices) {
  const auto graph = Read(Edge("0 1") + kVertex0 + kVertex1 + "FIX 1 0 1\n");
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_EQ(graph->fixed, (std::vector<NodeId>{1, 0}));
}

TEST(G2oIoTest, NormalizesQuaternionWithinTolerance) {
  const auto graph = Read("VERTEX_SE3:QUAT 0 0 0 0 0 0 0.6 0.8004\n");
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_NEAR(graph->vertices[0].pose.rotation.norm(), 1.0, 1e-15);
  EXPECT_NEAR(graph->vertices[0].pose.rotation.w(), 0.8004 / std::hypot(0.6, 0.8004), 1e-15);
}

struct BadInput {
  const char* name;
  std::string text;
  std::vector<std::string> expected;  // the message's start, then other parts of it
};

TEST(G2oIoTest, RefusesBadInputNamingTheLine) {
  const std::vector<BadInput> cases = {
      {"too few vertex fields",
       std::string(kVertex0) + "VERTEX_SE3:QUAT 1 0 0 0 0 0 1\n",
       {"line 2: VERTEX_SE3:QUAT 1: expected 8 values", "found 7"}},
      {"too many edge fields",
       std::string(kVertex0) + kVertex1 + Edge("0 1", "1 " + std::string(kIdentityInformation)),
       {"line 3: EDGE_SE3:QUAT 0 1: expected 30 values", "found 31"}},
      {"tag only", "VERTEX_SE3:QUAT\n", {"line 1: VERTEX_SE3:QUAT: expected 8 values", "found 0"}},
      {"not a number",
       std::string(kVertex0) + kVertex1 +
           Edge("0 1", "1 0 0 0 0 0 abc 0 0 0 0 1 0 0 0 1 0 0 1 0 1"),
       {"line 3: EDGE_SE3:QUAT 0 1: field I22: 'abc' is not a number"}},
      {"trailing garbage",
       "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 1x\n",
       {"line 1: VERTEX_SE3:QUAT 0: field qw: '1x' is not a number"}},
      {"nan",
       "VERTEX_SE3:QUAT 0 0 0 0 nan 0 0 1\n",
       {"line 1: VERTEX_SE3:QUAT 0: field qx: 'nan' is not finite"}},
      {"inf",
       "VERTEX_SE3:QUAT 0 0 -inf 0 0 0 0 1\n",
       {"line 1: VERTEX_SE3:QUAT 0: field y: '-inf' is not finite"}},
      {"out of range",
       "VERTEX_SE3:QUAT 0 1e999 0 0 0 0 0 1\n",
       {"line 1: VERTEX_SE3:QUAT 0: field x: '1e999' is not a number in the range of double"}},
      {"non-integer vertex id",
       "VERTEX_SE3:QUAT 1.5 0 0 0 0 0 0 1\n",
       {"line 1: VERTEX_SE3:QUAT: field id: '1.5' is not an integer id"}},
      {"non-integer edge id",
       std::string(kVertex0) + Edge("0 x"),
       {"line 2: EDGE_SE3:QUAT 0: field to: 'x' is not an integer id"}},
      {"duplicate vertex",
       std::string(kVertex0) + kVertex1 + kVertex0,
       {"line 3: VERTEX_SE3:QUAT 0: vertex id 0 is already defined on line 1"}},
      {"edge to a missing vertex",
       std::string(kVertex0) + kVertex1 + "\n" + Edge("0 1") + Edge("1 7"),
       {"line 5: EDGE_SE3:QUAT 1 7: vertex 7 is not defined by any VERTEX_SE3:QUAT line"}},
      {"self loop",
       std::string(kVertex0) + Edge("0 0"),
       {"line 2: EDGE_SE3:QUAT 0 0: edge connects vertex 0 to itself"}},
      {"fix of a missing vertex",
       std::string(kVertex0) + kVertex1 + "FIX 0 4\n",
       {"line 3: FIX 4: vertex 4 is not defined by any VERTEX_SE3:QUAT line"}},
      {"fix without ids",
       std::string(kVertex0) + "FIX\n",
       {"line 2: FIX: expected at least one vertex id"}},
      {"fix non-integer",
       std::string(kVertex0) + "FIX 0 a\n",
       {"line 2: FIX 0: field id: 'a' is not an integer id"}},
      {"quaternion norm",
       "VERTEX_SE3:QUAT 0 0 0 0 0 0 0 2\n",
       {"line 1: VERTEX_SE3:QUAT 0: quaternion norm 2 is not within 0.001 of 1"}},
      {"edge quaternion norm",
       std::string(kVertex0) + kVertex1 + "EDGE_SE3:QUAT 0 1 0 0 0 0 0 0 0.9 " +
           kIdentityInformation + "\n",
       {"line 3: EDGE_SE3:QUAT 0 1: quaternion norm 0.9 is not within 0.001 of 1"}},
      {"indefinite information",
       std::string(kVertex0) + kVertex1 + Edge("0 1", kIndefiniteInformation),
       {"line 3: EDGE_SE3:QUAT 0 1: information matrix is not positive definite (smallest "
        "eigenvalue -1)",
        "1 EDGE_SE3:QUAT lines in all", "(lines 3)", "--information=repair"}},
      {"unknown tag",
       std::string(kVertex0) + "VERTEX_XYZ 1 0 0 0\n",
       {"line 2: VERTEX_XYZ: unknown tag"}},
      {"2-D vertex", "VERTEX_SE2 0 0 0 0\n", {"line 1: VERTEX_SE2: 2-D graphs are not supported"}},
      {"2-D edge",
       std::string(kVertex0) + "EDGE_SE2 0 1 0 0 0 1 0 0 1 0 1\n",
       {"line 2: EDGE_SE2: 2-D graphs are not supported"}},
      {"edges without vertices", Edge("0 1"), {"no VERTEX_SE3:QUAT lines"}},
  };
  for (const BadInput& bad : cases) {
    SCOPED_TRACE(bad.name);
    const auto graph = Read(bad.text);
    ASSERT_FALSE(graph.ok());
    EXPECT_EQ(graph.status().code(), StatusCode::kInvalidArgument);
    const std::string& message = graph.status().message();
    EXPECT_EQ(message.rfind(bad.expected[0], 0), 0u) << message;  // a prefix: "line 3" ≠ "line 13"
    for (const std::string& expected : bad.expected) {
      EXPECT_NE(message.find(expected), std::string::npos)
          << "message: " << message << "\nexpected: " << expected;
    }
  }
}

// Vertices 0..9 and 9 edges i -> i+1, of which those in `bad` are indefinite; line of edge i is
// 11 + i.
std::string ChainWithIndefiniteEdges(const std::vector<int>& bad) {
  std::string text;
  for (int i = 0; i < 10; ++i) text += "VERTEX_SE3:QUAT " + std::to_string(i) + " 0 0 0 0 0 0 1\n";
  for (int i = 0; i < 9; ++i) {
    const bool indefinite = std::find(bad.begin(), bad.end(), i) != bad.end();
    text += Edge(std::to_string(i) + " " + std::to_string(i + 1),
                 indefinite ? kIndefiniteInformation : kIdentityInformation);
  }
  return text;
}

TEST(G2oIoTest, StrictNamesTheFirstFewOfAllIndefiniteEdges) {
  const auto graph = Read(ChainWithIndefiniteEdges({1, 2, 4, 5, 6, 7, 8}));
  ASSERT_FALSE(graph.ok());
  const std::string& message = graph.status().message();
  EXPECT_EQ(message.rfind("line 12: EDGE_SE3:QUAT 1 2: information matrix is not positive "
                          "definite (smallest eigenvalue -1)",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("7 EDGE_SE3:QUAT lines in all"), std::string::npos) << message;
  EXPECT_NE(message.find("(lines 12, 13, 15, 16, 17, ...)"), std::string::npos) << message;
}

TEST(G2oIoTest, RepairReplacesIndefiniteInformation) {
  G2oReadReport report;
  const auto graph =
      Read(ChainWithIndefiniteEdges({1, 2, 4, 5, 6, 7, 8}), InformationPolicy::kRepair, &report);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_EQ(report.repaired_information, 7);
  EXPECT_EQ(report.repaired_lines, (std::vector<int>{12, 13, 15, 16, 17}));
  for (const G2oEdge& edge : graph->edges) {
    EXPECT_TRUE(SqrtInformation(edge.information).ok()) << "line " << edge.line;
    EXPECT_EQ(edge.information, edge.information.transpose());
  }
  EXPECT_EQ(graph->edges[0].information, Matrix6d::Identity());  // untouched
  EXPECT_NE(graph->edges[1].information(0, 0), -1.0);
}

TEST(G2oIoTest, ReportIsOnlyFilledOnSuccess) {
  G2oReadReport report;
  report.repaired_information = 42;
  ASSERT_FALSE(
      Read(ChainWithIndefiniteEdges({1}) + "BOGUS\n", InformationPolicy::kRepair, &report).ok());
  EXPECT_EQ(report.repaired_information, 42);
  ASSERT_TRUE(Read(ChainWithIndefiniteEdges({}), InformationPolicy::kRepair, &report).ok());
  EXPECT_EQ(report.repaired_information, 0);
}

TEST(G2oIoTest, ParsesInformationPolicy) {
  for (const InformationPolicy policy : {InformationPolicy::kStrict, InformationPolicy::kRepair}) {
    const auto parsed = ParseInformationPolicy(ToString(policy));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, policy);
  }
  EXPECT_STREQ(ToString(InformationPolicy::kRepair), "repair");
  const auto bad = ParseInformationPolicy("fix");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("'fix'"), std::string::npos);
}

G2oGraph RandomGraph() {
  G2oGraph graph;
  for (unsigned i = 0; i < 20; ++i) {
    graph.vertices.push_back({static_cast<NodeId>(i) * 3 - 7, testing::RandomPose(i, 50.0)});
  }
  for (unsigned i = 0; i + 1 < 20; ++i) {
    G2oEdge edge;
    edge.from = graph.vertices[i].id;
    edge.to = graph.vertices[(i * 7 + 1) % 20].id;
    if (edge.from == edge.to) continue;
    edge.measurement = testing::RandomPose(100 + i, 1.0);
    edge.information = testing::RandomInformation(200 + i, 6, 1e-3, 1e5);
    edge.information = 0.5 * (edge.information + edge.information.transpose()).eval();
    graph.edges.push_back(edge);
  }
  graph.fixed = {graph.vertices[3].id, graph.vertices[0].id};
  return graph;
}

TEST(G2oIoTest, WriteThenReadIsExact) {
  const G2oGraph graph = RandomGraph();
  const std::string text = Write(graph);
  const auto read = Read(text);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ExpectSameNumbers(graph, *read);
  EXPECT_EQ(Write(*read), text);
}

TEST(G2oIoTest, WritesVerticesThenFixThenEdges) {
  std::istringstream lines(Write(RandomGraph()));
  std::string line;
  std::string tags;  // one letter per line, runs collapsed
  while (std::getline(lines, line)) {
    if (tags.empty() || tags.back() != line[0]) tags += line[0];
  }
  EXPECT_EQ(tags, "VFE");
}

TEST(G2oIoTest, WriteRefusesNonFiniteNumbers) {
  G2oGraph graph = RandomGraph();
  graph.edges[2].information(1, 4) = std::nan("");
  std::ostringstream out;
  const Status status = WriteG2o(out, graph);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("edge " + std::to_string(graph.edges[2].from)), std::string::npos)
      << status.message();
  EXPECT_TRUE(out.str().empty());
}

TEST(G2oIoTest, WriteFileWritesWholeFile) {
  const std::string path = TempPath("whole.g2o");
  const G2oGraph graph = RandomGraph();
  ASSERT_TRUE(WriteG2oFile(path, graph).ok());
  const auto read = ReadG2oFile(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ExpectSameNumbers(graph, *read);
  fs::remove(path);
  EXPECT_FALSE(AnyFileFor(path));  // no temporary left behind
}

TEST(G2oIoTest, FailedWriteFileLeavesNoFile) {
  const std::string missing_dir = TempPath("no_such_dir");
  fs::remove_all(missing_dir);
  const std::string path = missing_dir + "/out.g2o";
  const Status status = WriteG2oFile(path, RandomGraph());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find(path), std::string::npos) << status.message();
  EXPECT_FALSE(fs::exists(missing_dir));
  EXPECT_FALSE(fs::exists(path));
}

TEST(G2oIoTest, RefusedWriteFileKeepsTheOldFile) {
  const std::string path = TempPath("keep.g2o");
  { std::ofstream(path) << "old\n"; }
  G2oGraph graph = RandomGraph();
  graph.vertices[5].pose.translation.x() = std::numeric_limits<double>::infinity();
  ASSERT_FALSE(WriteG2oFile(path, graph).ok());
  std::ifstream in(path);
  std::string contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(contents, "old\n");
  fs::remove(path);
  EXPECT_FALSE(AnyFileFor(path));
}

TEST(G2oIoTest, ReadFileNamesTheMissingPath) {
  const auto graph = ReadG2oFile("/nonexistent/graph.g2o");
  ASSERT_FALSE(graph.ok());
  EXPECT_EQ(graph.status().code(), StatusCode::kNotFound);
  EXPECT_NE(graph.status().message().find("/nonexistent/graph.g2o"), std::string::npos);
}

// --- The shared public datasets (README table) ---

struct Dataset {
  const char* file;
  std::size_t vertices;
  std::size_t edges;
};

void PrintTo(const Dataset& dataset, std::ostream* out) { *out << dataset.file; }

class G2oDatasetTest : public ::testing::TestWithParam<Dataset> {};

TEST_P(G2oDatasetTest, CountsMatchAndRoundTripIsExact) {
  OASIS_REQUIRE_SHARED_FILE(path, std::string("posegraphs/") + GetParam().file);
  const auto graph = ReadG2oFile(path);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_EQ(graph->vertices.size(), GetParam().vertices);
  EXPECT_EQ(graph->edges.size(), GetParam().edges);
  EXPECT_TRUE(graph->fixed.empty());
  const auto again = Read(Write(*graph));
  ASSERT_TRUE(again.ok()) << again.status().ToString();
  ExpectSameNumbers(*graph, *again);
}

INSTANTIATE_TEST_SUITE_P(SharedData, G2oDatasetTest,
                         ::testing::Values(Dataset{"sphere2500.g2o", 2500, 4949},
                                           Dataset{"torus3D.g2o", 5000, 9048},
                                           Dataset{"parking-garage.g2o", 1661, 6275},
                                           Dataset{"smallGrid3D.g2o", 125, 297},
                                           Dataset{"tinyGrid3D.g2o", 9, 11},
                                           Dataset{"sphere_bignoise_vertex3.g2o", 2200, 8647}),
                         [](const ::testing::TestParamInfo<Dataset>& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });

TEST(G2oIoTest, ParkingGarageIsNearlySingularButAccepted) {
  OASIS_REQUIRE_SHARED_FILE(path, "posegraphs/parking-garage.g2o");
  G2oReadReport report;
  const auto graph = ReadG2oFile(path, {}, &report);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_EQ(report.repaired_information, 0);
  double smallest = std::numeric_limits<double>::infinity();
  for (const G2oEdge& edge : graph->edges) {
    smallest = std::min(
        smallest,
        Eigen::SelfAdjointEigenSolver<Matrix6d>(edge.information).eigenvalues().minCoeff());
  }
  EXPECT_GT(smallest, 0.0);
  EXPECT_LT(smallest, 1e-6);  // the point of this test: tiny but positive eigenvalues pass
}

TEST(G2oIoTest, CubicleIsRefusedInStrictMode) {
  OASIS_REQUIRE_SHARED_FILE(path, "posegraphs/cubicle.g2o");
  const auto graph = ReadG2oFile(path);
  ASSERT_FALSE(graph.ok());
  const std::string& message = graph.status().message();
  EXPECT_NE(message.find(": line "), std::string::npos) << message;
  EXPECT_NE(message.find("5021 EDGE_SE3:QUAT lines"), std::string::npos) << message;
  EXPECT_NE(message.find("--information=repair"), std::string::npos) << message;
}

TEST(G2oIoTest, CubicleIsRepaired) {
  OASIS_REQUIRE_SHARED_FILE(path, "posegraphs/cubicle.g2o");
  G2oReadOptions options;
  options.information = InformationPolicy::kRepair;
  G2oReadReport report;
  const auto graph = ReadG2oFile(path, options, &report);
  ASSERT_TRUE(graph.ok()) << graph.status().ToString();
  EXPECT_EQ(graph->vertices.size(), 5750u);
  EXPECT_EQ(graph->edges.size(), 16869u);
  EXPECT_EQ(report.repaired_information, 5021);
  EXPECT_EQ(report.repaired_lines.size(), 5u);
}

TEST(G2oIoTest, TwoDimensionalDatasetIsRefused) {
  OASIS_REQUIRE_SHARED_FILE(path, "posegraphs/intel.g2o");
  const auto graph = ReadG2oFile(path);
  ASSERT_FALSE(graph.ok());
  EXPECT_NE(graph.status().message().find("line 1: VERTEX_SE2: 2-D graphs are not supported"),
            std::string::npos)
      << graph.status().message();
}

}  // namespace
}  // namespace oasis
