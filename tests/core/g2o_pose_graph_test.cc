#include "oasis/core/g2o_pose_graph.h"

#include <gtest/gtest.h>

#include <sstream>

#include "oasis/factors/depth_factor.h"
#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

G2oGraph SmallG2o() {
  G2oGraph g2o;
  for (int i = 0; i < 4; ++i) g2o.vertices.push_back({i, testing::RandomPose(i), 0});
  for (int i = 0; i < 3; ++i) {
    g2o.edges.push_back({i, i + 1, testing::RandomPose(10 + i, 0.5),
                         testing::RandomInformation(i, 6), 0});
  }
  return g2o;
}

TEST(G2oPoseGraphTest, FixesTheFirstVertexWhenTheFileHasNoGauge) {
  auto graph = PoseGraphFromG2o(SmallG2o());
  ASSERT_TRUE(graph.ok());
  EXPECT_TRUE(graph->IsFixed(0));
  G2oToGraphOptions options;
  options.fix_first_vertex_without_gauge = false;
  auto free_graph = PoseGraphFromG2o(SmallG2o(), options);
  ASSERT_TRUE(free_graph.ok());
  EXPECT_FALSE(free_graph->has_gauge());
}

TEST(G2oPoseGraphTest, RoundTripsThroughTheGraph) {
  G2oGraph g2o = SmallG2o();
  g2o.fixed = {2};
  auto graph = PoseGraphFromG2o(g2o);
  ASSERT_TRUE(graph.ok());
  EXPECT_FALSE(graph->IsFixed(0));
  auto depth = DepthFactor::Create(1.0, 1.0);
  ASSERT_TRUE(depth.ok());
  ASSERT_TRUE(graph->AddFactor(std::make_shared<DepthFactor>(*depth), {1}).ok());
  int skipped = -1;
  const G2oGraph back = PoseGraphToG2o(*graph, &skipped);
  EXPECT_EQ(skipped, 1);
  ASSERT_EQ(back.vertices.size(), g2o.vertices.size());
  ASSERT_EQ(back.edges.size(), g2o.edges.size());
  EXPECT_EQ(back.fixed, std::vector<NodeId>{2});
  for (size_t i = 0; i < g2o.edges.size(); ++i) {
    EXPECT_EQ(back.edges[i].from, g2o.edges[i].from);
    EXPECT_EQ(back.edges[i].to, g2o.edges[i].to);
    EXPECT_EQ(back.edges[i].information, g2o.edges[i].information);
    EXPECT_LT(back.edges[i].measurement.Minus(g2o.edges[i].measurement).norm(), 1e-15);
  }
}

TEST(G2oPoseGraphTest, ErrorsNameTheLine) {
  G2oGraph g2o = SmallG2o();
  g2o.edges[1].information(0, 0) = -5.0;
  g2o.edges[1].line = 17;
  auto graph = PoseGraphFromG2o(g2o);
  ASSERT_FALSE(graph.ok());
  EXPECT_NE(graph.status().message().find("line 17"), std::string::npos)
      << graph.status().message();
}

}  // namespace
}  // namespace oasis
