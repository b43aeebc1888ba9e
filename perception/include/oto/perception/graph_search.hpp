#pragma once
// Shortest paths over traversable floor cells: A* between two cells, and a
// bounded Dijkstra from one cell (distances to many targets at once, which is
// what the viewpoint distance matrices need). Step costs are 3D distances
// between cell centres, raised near obstacles (TraversabilityMap::step_cost).

#include <cstdint>
#include <optional>
#include <vector>

#include "oto/core/cell_map.hpp"
#include "oto/perception/traversability.hpp"

namespace oto::perception {

struct GridPath {
  std::vector<size_t> cells;  // from start to goal, inclusive
  double length_m = 0.0;  // geometric length through the cell centres
  double cost_m = 0.0;    // what the search minimised (length with proximity cost)
};

// A* with per-cell scratch arrays over the whole grid, reused from search to
// search (a generation stamp marks what the current search wrote), so that
// the many short searches of a planning cycle do no hashing or allocation.
class PathSearch {
 public:
  explicit PathSearch(const TraversabilityMap& trav) : trav_(trav) {}
  // nullopt if the goal is unreachable within max_expansions. A heuristic
  // weight w > 1 trades optimality (cost at most w x optimal) for speed.
  std::optional<GridPath> astar(size_t start, size_t goal, size_t max_expansions = 2'000'000,
                                double heuristic_weight = 1.0);
  // Work done so far (for the planner's per-cycle statistics).
  size_t searches() const { return searches_; }
  size_t expansions() const { return expansions_; }

 private:
  const TraversabilityMap& trav_;
  // What a search knows of a cell, in one record rather than three arrays:
  // the grid is large and a search touches cells all over it.
  struct Node {
    double g;         // path cost from the start
    uint32_t parent;  // cell index
    uint32_t stamp;   // the search (generation) that wrote g and parent
  };
  std::vector<Node> nodes_;
  uint32_t generation_ = 0;
  size_t searches_ = 0, expansions_ = 0;
};

// One-off search (allocates its scratch arrays).
std::optional<GridPath> astar(const TraversabilityMap& trav, size_t start, size_t goal,
                              size_t max_expansions = 2'000'000);

class DistanceField {
 public:
  // Expands from `source` up to max_distance_m (of path cost).
  DistanceField(const TraversabilityMap& trav, size_t source, double max_distance_m);
  // Path cost (TraversabilityMap::step_cost summed) from the source.
  std::optional<double> distance_m(size_t cell) const;
  // Path from the source to a reached cell.
  std::optional<GridPath> path_to(size_t cell) const;
  size_t num_reached() const { return reached_.size(); }
  // Reached cells by distance (ties by index): deterministic whatever the hashing.
  std::vector<size_t> reached_by_distance() const;
  size_t source() const { return source_; }

 private:
  const OccupancyMap& map_;
  size_t source_;
  struct Reached {
    double distance_m;
    size_t parent;
  };
  CellMap<Reached> reached_;
};

}  // namespace oto::perception
