#include "oto/perception/graph_search.hpp"

#include <algorithm>
#include <limits>
#include <queue>
#include <stdexcept>

namespace oto::perception {

namespace {

struct Open {
  double f;
  double g;
  size_t cell;
  // Ties broken by cell index so the search order is deterministic.
  bool operator>(const Open& o) const { return f != o.f ? f > o.f : cell > o.cell; }
};
using Heap = std::priority_queue<Open, std::vector<Open>, std::greater<Open>>;

template <class Parent>
GridPath unwind(const OccupancyMap& map, Parent parent, size_t start, size_t goal, double cost) {
  GridPath p;
  p.cost_m = cost;
  for (size_t c = goal;; c = parent(c)) {
    p.cells.push_back(c);
    if (c == start) break;
  }
  std::reverse(p.cells.begin(), p.cells.end());
  for (size_t k = 1; k < p.cells.size(); ++k)
    p.length_m += (map.center_W(p.cells[k]) - map.center_W(p.cells[k - 1])).norm();
  return p;
}

}  // namespace

std::optional<GridPath> PathSearch::astar(size_t start, size_t goal, size_t max_expansions,
                                          double heuristic_weight) {
  if (!trav_.is_traversable(start) || !trav_.is_traversable(goal)) return std::nullopt;
  const auto& map = trav_.map();
  const size_t n_cells = map.grid().size();
  if (n_cells >= std::numeric_limits<uint32_t>::max()) throw std::length_error("PathSearch: grid too large");
  if (nodes_.size() != n_cells) {
    nodes_.assign(n_cells, Node{0.0, 0, 0});
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: clear the stamps once
    for (Node& node : nodes_) node.stamp = 0;
    generation_ = 1;
  }
  ++searches_;
  const Eigen::Vector3d goal_W = map.center_W(goal);
  nodes_[start] = {0.0, static_cast<uint32_t>(start), generation_};
  Heap open;
  open.push({heuristic_weight * (map.center_W(start) - goal_W).norm(), 0.0, start});
  size_t expansions = 0;
  while (!open.empty() && expansions < max_expansions) {
    const Open cur = open.top();
    open.pop();
    if (cur.g > nodes_[cur.cell].g) continue;  // stale entry
    if (cur.cell == goal)
      return unwind(
          map, [&](size_t c) { return static_cast<size_t>(nodes_[c].parent); }, start, goal, cur.g);
    ++expansions;
    ++expansions_;
    const double penalty_here = trav_.proximity_penalty(cur.cell);
    trav_.for_each_neighbour_local(cur.cell, [&](size_t n, double step_m, int64_t x, int64_t y, int64_t z) {
      // step_cost(cur.cell, n, step_m), with the current cell's penalty looked up once.
      const double ng = cur.g + step_m * (1.0 + 0.5 * (penalty_here + trav_.proximity_penalty(n)));
      Node& node = nodes_[n];
      if (node.stamp == generation_ && node.g <= ng) return;
      node = {ng, static_cast<uint32_t>(cur.cell), generation_};
      open.push({ng + heuristic_weight * (map.center_W_of_local(x, y, z) - goal_W).norm(), ng, n});
    });
  }
  return std::nullopt;
}

std::optional<GridPath> astar(const TraversabilityMap& trav, size_t start, size_t goal, size_t max_expansions) {
  PathSearch search(trav);
  return search.astar(start, goal, max_expansions);
}

DistanceField::DistanceField(const TraversabilityMap& trav, size_t source, double max_distance_m)
    : map_(trav.map()), source_(source), reached_(4096) {
  if (!trav.is_traversable(source)) return;
  reached_.try_emplace(source).first = {0.0, source};
  Heap open;
  open.push({0.0, 0.0, source});
  while (!open.empty()) {
    const Open cur = open.top();
    open.pop();
    if (cur.g > reached_.find(cur.cell)->distance_m) continue;
    trav.for_each_neighbour(cur.cell, [&](size_t n, double step_m) {
      const double ng = cur.g + trav.step_cost(cur.cell, n, step_m);
      if (ng > max_distance_m) return;
      auto [r, inserted] = reached_.try_emplace(n);
      if (!inserted && r.distance_m <= ng) return;
      r = {ng, cur.cell};
      open.push({ng, ng, n});
    });
  }
}

std::optional<double> DistanceField::distance_m(size_t cell) const {
  const Reached* r = reached_.find(cell);
  if (r == nullptr) return std::nullopt;
  return r->distance_m;
}

std::vector<size_t> DistanceField::reached_by_distance() const {
  std::vector<std::pair<double, size_t>> by;
  by.reserve(reached_.size());
  reached_.for_each([&](size_t cell, const Reached& r) { by.emplace_back(r.distance_m, cell); });
  std::sort(by.begin(), by.end());
  std::vector<size_t> out;
  out.reserve(by.size());
  for (const auto& [d, cell] : by) out.push_back(cell);
  return out;
}

std::optional<GridPath> DistanceField::path_to(size_t cell) const {
  const auto d = distance_m(cell);
  if (!d) return std::nullopt;
  return unwind(map_, [&](size_t c) { return reached_.find(c)->parent; }, source_, cell, *d);
}

}  // namespace oto::perception
