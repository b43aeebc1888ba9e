#pragma once
// Shortest paths over traversable floor cells: A* between two cells, and a
// bounded Dijkstra from one cell (distances to many targets at once, which is
// what the viewpoint distance matrices need). Step costs are 3D distances
// between cell centres.

#include <optional>
#include <unordered_map>
#include <vector>

#include "oto/planner/traversability.hpp"

namespace oto::planner {

struct GridPath {
  std::vector<size_t> cells;  // from start to goal, inclusive
  double length_m = 0.0;
};

// nullopt if the goal is unreachable within max_expansions.
std::optional<GridPath> astar(const TraversabilityMap& trav, size_t start, size_t goal,
                              size_t max_expansions = 2'000'000);

class DistanceField {
 public:
  // Expands from `source` up to max_distance_m.
  DistanceField(const TraversabilityMap& trav, size_t source, double max_distance_m);
  std::optional<double> distance_m(size_t cell) const;
  // Path from the source to a reached cell.
  std::optional<GridPath> path_to(size_t cell) const;
  size_t num_reached() const { return dist_.size(); }
  size_t source() const { return source_; }

 private:
  size_t source_;
  std::unordered_map<size_t, double> dist_;
  std::unordered_map<size_t, size_t> parent_;
};

}  // namespace oto::planner
