#include "oto/planners/gbp/ground_graph.hpp"

#include <algorithm>
#include <limits>
#include <queue>

#include "oto/planners/sampling/ground_edges.hpp"

namespace oto::planners::gbp {

using sampling::edge_traversable;

int GroundGraph::add_vertex(size_t cell, const Eigen::Vector3d& base_W) {
  vertices_.push_back({cell, base_W});
  edges_.emplace_back();
  return size() - 1;
}

bool GroundGraph::has_edge(int a, int b) const {
  const auto& e = edges_[a];
  return std::any_of(e.begin(), e.end(), [&](const Edge& x) { return x.to == b; });
}

void GroundGraph::add_edge(int a, int b) {
  if (a == b || has_edge(a, b)) return;
  const double length = (vertices_[a].base_W - vertices_[b].base_W).norm();
  edges_[a].push_back({b, length});
  edges_[b].push_back({a, length});
  ++num_edges_;
}

void GroundGraph::remove_edge(int a, int b) {
  if (!has_edge(a, b)) return;
  auto drop = [](std::vector<Edge>& e, int to) {
    e.erase(std::remove_if(e.begin(), e.end(), [&](const Edge& x) { return x.to == to; }), e.end());
  };
  drop(edges_[a], b);
  drop(edges_[b], a);
  --num_edges_;
}

int GroundGraph::nearest(const Eigen::Vector3d& p_W) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int v = 0; v < size(); ++v) {
    const double d = (vertices_[v].base_W - p_W).squaredNorm();
    if (d < best_d) best_d = d, best = v;
  }
  return best;
}

std::vector<int> GroundGraph::within(const Eigen::Vector3d& p_W, double radius_m) const {
  std::vector<int> out;
  for (int v = 0; v < size(); ++v)
    if ((vertices_[v].base_W - p_W).squaredNorm() <= radius_m * radius_m) out.push_back(v);
  return out;
}

GroundGraph::ShortestPaths GroundGraph::shortest_paths(int source) const {
  ShortestPaths sp;
  sp.source = source;
  sp.distance_m.assign(vertices_.size(), std::numeric_limits<double>::infinity());
  sp.parent.assign(vertices_.size(), -1);
  if (source < 0 || source >= size()) return sp;
  using Item = std::pair<double, int>;  // (distance, vertex): ties by index
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  sp.distance_m[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > sp.distance_m[u]) continue;
    for (const Edge& e : edges_[u]) {
      const double nd = d + e.length_m;
      if (nd < sp.distance_m[e.to]) {
        sp.distance_m[e.to] = nd;
        sp.parent[e.to] = u;
        open.push({nd, e.to});
      }
    }
  }
  return sp;
}

std::vector<int> GroundGraph::ShortestPaths::path_to(int v) const {
  std::vector<int> path;
  if (v < 0 || v >= static_cast<int>(distance_m.size()) ||
      distance_m[v] == std::numeric_limits<double>::infinity())
    return path;
  for (int u = v; u >= 0; u = parent[u]) path.push_back(u);
  std::reverse(path.begin(), path.end());
  return path;
}

int connect_within(GroundGraph& graph, int v, const perception::TraversabilityMap& trav, double radius_m) {
  int added = 0;
  const Eigen::Vector3d p = graph.vertex(v).base_W;
  for (int u : graph.within(p, radius_m)) {
    if (u == v || graph.has_edge(u, v)) continue;
    if (!edge_traversable(trav, graph.vertex(u).base_W, p)) continue;
    graph.add_edge(u, v);
    ++added;
  }
  return added;
}

}  // namespace oto::planners::gbp
