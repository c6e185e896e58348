#include "oasis/planning/roadmap.h"

#include <algorithm>
#include <limits>

namespace oasis {

int Roadmap::AddVertex(const Pose3& pose, int chain_index) {
  RoadmapVertex vertex;
  vertex.pose = pose;
  vertex.chain_index = chain_index;
  vertices_.push_back(std::move(vertex));
  return num_vertices() - 1;
}

int Roadmap::AddEdge(int from, int to, bool on_chain, EdgeInformation information) {
  edges_.push_back(RoadmapEdge{from, to, on_chain, std::move(information)});
  vertices_[from].out_edges.push_back(num_edges() - 1);
  return num_edges() - 1;
}

// Linear scans: a planning event makes at most a few thousand vertices, and each query is
// negligible beside the edge information it leads to.
int Roadmap::Nearest(const Eigen::Vector3d& point) const {
  int nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int v = 0; v < num_vertices(); ++v) {
    if (!vertices_[v].connectable()) continue;
    const double distance = (vertices_[v].pose.translation - point).squaredNorm();
    if (distance < best) {
      best = distance;
      nearest = v;
    }
  }
  return nearest;
}

std::vector<int> Roadmap::Near(const Eigen::Vector3d& point, double radius,
                               const std::vector<int>& excluded) const {
  std::vector<int> near;
  for (int v = 0; v < num_vertices(); ++v) {
    if (!vertices_[v].connectable()) continue;
    if (std::find(excluded.begin(), excluded.end(), v) != excluded.end()) continue;
    if ((vertices_[v].pose.translation - point).squaredNorm() <= radius * radius) near.push_back(v);
  }
  return near;
}

void Roadmap::Clear() {
  vertices_.clear();
  edges_.clear();
}

}  // namespace oasis
