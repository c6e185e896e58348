// Roadmap: the planner's rapidly-exploring random graph (RRG). Vertices are poses; directed edges
// carry their delta information, computed once when the edge is made. Vertex 0 is the current
// pose (the root); the look-ahead chain (vertices on the nominal policy) is linked by chain edges
// only, so a revisit leaves and rejoins the policy at the root — where exploration stopped.
#pragma once

#include <functional>
#include <vector>

#include "oasis/base/pose3.h"
#include "oasis/planning/edge_information.h"

namespace oasis {

struct RoadmapVertex {
  Pose3 pose;
  int chain_index = -1;          // 0 for the root, k for the k-th look-ahead pose, −1 if sampled
  std::vector<int> out_edges;    // edge indices
  std::vector<int> candidates;   // candidate indices that reached this vertex (some pruned)

  bool on_chain() const { return chain_index >= 0; }
  // The root and the sampled vertices: those revisit paths can use.
  bool connectable() const { return chain_index <= 0; }
};

struct RoadmapEdge {
  int from = 0;
  int to = 0;
  bool on_chain = false;   // part of the nominal policy: no revisit distance
  EdgeInformation information;
};

class Roadmap {
 public:
  int AddVertex(const Pose3& pose, int chain_index);
  int AddEdge(int from, int to, bool on_chain, EdgeInformation information);

  // The connectable vertex nearest to `point` (−1 when there is none).
  int Nearest(const Eigen::Vector3d& point) const;
  // Connectable vertices within `radius` of `point`, ascending, except `excluded`.
  std::vector<int> Near(const Eigen::Vector3d& point, double radius,
                        const std::vector<int>& excluded) const;

  void Clear();
  int num_vertices() const { return static_cast<int>(vertices_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  const RoadmapVertex& vertex(int v) const { return vertices_[v]; }
  RoadmapVertex& mutable_vertex(int v) { return vertices_[v]; }
  const RoadmapEdge& edge(int e) const { return edges_[e]; }

 private:
  std::vector<RoadmapVertex> vertices_;
  std::vector<RoadmapEdge> edges_;
};

}  // namespace oasis
