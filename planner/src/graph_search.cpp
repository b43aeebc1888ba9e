#include "oto/planner/graph_search.hpp"

#include <algorithm>
#include <queue>

namespace oto::planner {

namespace {

struct Open {
  double f;
  double g;
  size_t cell;
  // Ties broken by cell index so the search order is deterministic.
  bool operator>(const Open& o) const { return f != o.f ? f > o.f : cell > o.cell; }
};
using Heap = std::priority_queue<Open, std::vector<Open>, std::greater<Open>>;

GridPath unwind(const std::unordered_map<size_t, size_t>& parent, size_t start, size_t goal, double length) {
  GridPath p;
  p.length_m = length;
  for (size_t c = goal;; c = parent.at(c)) {
    p.cells.push_back(c);
    if (c == start) break;
  }
  std::reverse(p.cells.begin(), p.cells.end());
  return p;
}

}  // namespace

std::optional<GridPath> astar(const TraversabilityMap& trav, size_t start, size_t goal, size_t max_expansions) {
  if (!trav.is_traversable(start) || !trav.is_traversable(goal)) return std::nullopt;
  const auto& map = trav.map();
  const Eigen::Vector3d goal_W = map.center_W(goal);
  std::unordered_map<size_t, double> g{{start, 0.0}};
  std::unordered_map<size_t, size_t> parent{{start, start}};
  Heap open;
  open.push({(map.center_W(start) - goal_W).norm(), 0.0, start});
  size_t expansions = 0;
  while (!open.empty() && expansions < max_expansions) {
    const Open cur = open.top();
    open.pop();
    if (cur.g > g[cur.cell]) continue;  // stale entry
    if (cur.cell == goal) return unwind(parent, start, goal, cur.g);
    ++expansions;
    const Eigen::Vector3d p = map.center_W(cur.cell);
    trav.for_each_neighbour(cur.cell, [&](size_t n) {
      const Eigen::Vector3d q = map.center_W(n);
      const double ng = cur.g + (q - p).norm();
      auto it = g.find(n);
      if (it != g.end() && it->second <= ng) return;
      g[n] = ng;
      parent[n] = cur.cell;
      open.push({ng + (q - goal_W).norm(), ng, n});
    });
  }
  return std::nullopt;
}

DistanceField::DistanceField(const TraversabilityMap& trav, size_t source, double max_distance_m)
    : source_(source) {
  if (!trav.is_traversable(source)) return;
  const auto& map = trav.map();
  dist_[source] = 0.0;
  parent_[source] = source;
  Heap open;
  open.push({0.0, 0.0, source});
  while (!open.empty()) {
    const Open cur = open.top();
    open.pop();
    if (cur.g > dist_[cur.cell]) continue;
    const Eigen::Vector3d p = map.center_W(cur.cell);
    trav.for_each_neighbour(cur.cell, [&](size_t n) {
      const double ng = cur.g + (map.center_W(n) - p).norm();
      if (ng > max_distance_m) return;
      auto it = dist_.find(n);
      if (it != dist_.end() && it->second <= ng) return;
      dist_[n] = ng;
      parent_[n] = cur.cell;
      open.push({ng, ng, n});
    });
  }
}

std::optional<double> DistanceField::distance_m(size_t cell) const {
  const auto it = dist_.find(cell);
  if (it == dist_.end()) return std::nullopt;
  return it->second;
}

std::optional<GridPath> DistanceField::path_to(size_t cell) const {
  const auto d = distance_m(cell);
  if (!d) return std::nullopt;
  return unwind(parent_, source_, cell, *d);
}

}  // namespace oto::planner
