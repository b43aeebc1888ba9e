#include "oto/planners/tare/viewpoint_graph.hpp"

#include <limits>
#include <queue>

#include "oto/perception/roadmap.hpp"

namespace oto::planners::tare {

ViewpointGraph::ViewpointGraph(const LocalViewpoints& local, const perception::TraversabilityMap& trav)
    : edges_(local.lattice.size()) {
  const int side = 2 * local.lattice_half + 1;
  std::vector<int> at(static_cast<size_t>(side) * side, -1);
  auto slot = [&](int i, int j) { return static_cast<size_t>(j + local.lattice_half) * side + (i + local.lattice_half); };
  for (int k = 0; k < static_cast<int>(local.lattice.size()); ++k) at[slot(local.lattice[k].i, local.lattice[k].j)] = k;
  // Each unordered neighbour pair once: east, north-east, north, north-west.
  const int offsets[4][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}};
  for (int a = 0; a < static_cast<int>(local.lattice.size()); ++a) {
    const LatticeNode& na = local.lattice[a];
    for (const auto& o : offsets) {
      const int i = na.i + o[0], j = na.j + o[1];
      if (i < -local.lattice_half || i > local.lattice_half || j > local.lattice_half) continue;
      const int b = at[slot(i, j)];
      if (b < 0) continue;
      const LatticeNode& nb = local.lattice[b];
      if (!straight_traversable(trav, na.base_W, nb.base_W)) continue;
      const double c = (nb.base_W - na.base_W).norm();
      edges_[a].push_back({b, c});
      edges_[b].push_back({a, c});
      ++num_edges_;
    }
  }
}

const std::vector<double>& ViewpointGraph::field(int source) const {
  auto it = fields_.find(source);
  if (it != fields_.end()) return it->second;
  std::vector<double> dist(edges_.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, n] = open.top();
    open.pop();
    if (d > dist[n]) continue;
    for (const Edge& e : edges_[n])
      if (d + e.cost < dist[e.to]) {
        dist[e.to] = d + e.cost;
        open.push({dist[e.to], e.to});
      }
  }
  return fields_.emplace(source, std::move(dist)).first->second;
}

double ViewpointGraph::distance_m(int from_node, int to_node) const { return field(from_node)[to_node]; }

}  // namespace oto::planners::tare
