#pragma once
// Where a ground vehicle can drive, judged from the robot's own map: a floor
// cell is an occupied cell with known free space above it; it is traversable
// when no occupied cell lies within the footprint (plus margin) at body
// height. Floor cells in the same column at different heights are separate
// nodes, so decks and ramps of a multi-level world need nothing special.
// Neighbours: the 8 horizontal directions, floor height changing by at most
// max_step_cells (one cell at 0.3 m covers ramps up to ~45° locally; real
// ramps are gentle, and obstacles taller than a step are caught by the
// clearance test).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "oto/planner/occupancy_map.hpp"

namespace oto::planner {

class TraversabilityMap {
 public:
  struct Config {
    double body_height_m = 1.0;       // no occupied cells up to here above the floor
    double footprint_radius_m = 0.3;
    double safety_margin_m = 0.25;    // clearance beyond the footprint (the follower cuts corners)
    int max_step_cells = 1;
    double floor_fill_m = 3.0;        // unseen floor is filled between known floor this close
    void validate() const;
  };

  TraversabilityMap(const OccupancyMap& map, const Config& config);

  // Forget cached answers (call after the map changed).
  void invalidate();

  const OccupancyMap& map() const { return map_; }
  bool is_floor(size_t cell) const;
  bool is_traversable(size_t cell) const;
  // Where the vehicle base stands on a floor cell (the floor is mid-cell).
  Eigen::Vector3d base_W(size_t cell) const { return map_.center_W(cell); }

  // Highest traversable floor cell in the column under p_W within max_drop_m,
  // else within radius_m horizontally (nearest first), else nullopt.
  std::optional<size_t> floor_near(const Eigen::Vector3d& p_W, double max_drop_m, double radius_m) const;

  // Traversable neighbours of a traversable floor cell.
  template <class F>
  void for_each_neighbour(size_t cell, F&& f) const;

 private:
  bool compute_traversable(size_t cell) const;
  bool is_known_floor(int64_t x, int64_t y, int64_t z) const;

  const OccupancyMap& map_;
  Config config_;
  int body_cells_;
  int fill_cells_;
  double clearance_m_;
  std::vector<std::array<int, 2>> disk_;  // footprint offsets
  mutable std::vector<uint8_t> cache_;    // 0 unknown, 1 no, 2 yes
};

template <class F>
void TraversabilityMap::for_each_neighbour(size_t cell, F&& f) const {
  const auto& g = map_.grid();
  const auto l = g.local(cell);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      // Prefer the same height, then one step up or down.
      for (int k = 0; k <= 2 * config_.max_step_cells; ++k) {
        const int dz = (k + 1) / 2 * (k % 2 ? 1 : -1);
        if (!g.contains_local(l.x() + dx, l.y() + dy, l.z() + dz)) continue;
        const size_t n = g.index_of_local(l.x() + dx, l.y() + dy, l.z() + dz);
        if (is_traversable(n)) {
          f(n);
          break;
        }
      }
    }
}

}  // namespace oto::planner
