#pragma once
// Where a ground vehicle can drive, judged from the robot's own map: a floor
// cell is an occupied cell with known free space above it; it is traversable
// when its neighbours are floor too (the footprint is supported: the top of a
// wall is not a floor) and no occupied cell lies within the footprint (plus a
// hard margin) at body height. Between the hard margin and a wider comfort margin a cell is
// traversable but dearer to cross, so paths keep to the middle of corridors
// and round corners widely, yet still pass doors only a little wider than
// the vehicle. Floor cells in the same column at different heights are separate
// nodes, so decks and ramps of a multi-level world need nothing special.
// Neighbours: the 8 horizontal directions, floor height changing by at most
// max_step_cells (one cell at 0.3 m covers ramps up to ~45° locally; real
// ramps are gentle, and obstacles taller than a step are caught by the
// clearance test).

#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "oto/perception/occupancy_map.hpp"

namespace oto::perception {

// The k-th height offset of a column search, nearest first and up before
// down on ties: 0, +1, -1, +2, -2, ...
constexpr int nearest_first_offset(int k) { return (k + 1) / 2 * (k % 2 ? 1 : -1); }

class TraversabilityMap {
 public:
  struct Config {
    double body_height_m = 1.0;       // no occupied cells up to here above the floor
    double footprint_radius_m = 0.3;
    double safety_margin_m = 0.15;    // hard clearance beyond the footprint
    double comfort_margin_m = 0.45;   // beyond the footprint: closer than this costs extra
    double proximity_cost = 2.0;      // extra step cost (x distance) at the hard margin, 0 at comfort
    int max_step_cells = 1;
    // Unseen floor is filled between known floor this close (of its layer,
    // or a layer up or down on the far side: the ring gaps of a ramp).
    double floor_fill_m = 3.0;
    // Every 8-neighbour must be floor (keeps the robot off wall tops and deck
    // edges). Off only for escaping a pocket: a gap the body fits through with
    // less than a cell to spare each side has walls in the neighbour cells.
    bool require_support = true;
    // A neighbour whose cell level with the floor is occupied and has an
    // obstacle on it counts as support: the jamb of a door narrower than
    // three cells stands in the door cells' neighbours. Off: those
    // neighbours have no floor, and the door is closed to the planner.
    bool support_under_obstacles = false;
    // A neighbour never observed (no free space seen from a step below its
    // level to a step above, nothing above its level) counts as support if at least five neighbours
    // are floor: the floor beyond a door is unseen until the robot looks
    // straight through from about 3 m (the LiDAR's lowest ring), and without
    // it the door cell, and the room behind, are closed to the planner. Wall
    // tops and deck edges still fail: the air beside them has been seen.
    bool unseen_supports = false;
    // A cell whose centre lies closer to an obstacle than the hard clearance
    // is still traversable if a point within this distance of its centre
    // (a 5 cm lattice, the best point then refined to 1 cm) keeps the clearance: a 0.75 m door holds the 0.6 m
    // body with 7.5 cm each side, but the nearest cell centre of a 0.3 m grid
    // can lie 0.15 m off the door's middle. Obstacles are then the extents
    // of their cells' returns, not the first return (which may lie anywhere
    // along a jamb's cell). 0: centres and first returns only. The path runs
    // through cell centres, so this needs navigation that finds its own way
    // (the local planner), not a follower of the path.
    double subcell_search_m = 0.0;
    // With subcell_search_m: how far a return may lie beyond the surface it
    // hit (the sensor's range noise bound, e.g. 3 sigma). Each return widens
    // its cell's extent, so over many scans the extent grows by the noise's
    // extremes and a door with centimetres to spare closes; extents are
    // taken this much smaller on each side. 0: as returned.
    double return_noise_m = 0.0;
    // The keys a config file sets (see oto/sim/yaml_fields.hpp).
    static void fields(auto& v, auto& c) {
      v("safety_margin_m", c.safety_margin_m);
      v("comfort_margin_m", c.comfort_margin_m);
      v("proximity_cost", c.proximity_cost);
      v("max_step_cells", c.max_step_cells);
      v("floor_fill_m", c.floor_fill_m);
      v("subcell_search_m", c.subcell_search_m);
      v("return_noise_m", c.return_noise_m);
      v("support_under_obstacles", c.support_under_obstacles);
      v("unseen_supports", c.unseen_supports);
    }
    void validate() const;
  };

  TraversabilityMap(const OccupancyMap& map, const Config& config);

  // Forget all cached answers.
  void invalidate();
  // Columns (at every height) where the robot's motion was refused: not
  // traversable whatever the map says (a hole narrower than a cell reads as
  // floor: its far wall's returns lie in the floor's layer). Replaces the
  // previous set: the cells within radius_m of each place.
  void set_blocked(const std::vector<Eigen::Vector3d>& places_W, double radius_m);
  // Remember the cells the map's last insert changed (call after each
  // insert); refresh() then forgets only the cached answers those cells can
  // reach: the same answers as invalidate(), without recomputing the parts of
  // the map the changes cannot reach.
  void note_last_insert();
  void refresh();

  const OccupancyMap& map() const { return map_; }
  bool is_floor(size_t cell) const;
  // Inline: the searches' inner loops ask it for every neighbour.
  bool is_traversable(size_t cell) const { return cached(cell) >= 2; }
  // Distance from the column centre to the nearest obstacle at body height,
  // capped at the comfort clearance; 0 for cells that are not traversable.
  double clearance_m(size_t cell) const;
  double comfort_clearance_m() const { return comfort_m_; }
  double hard_clearance_m() const { return clearance_m_; }
  // Extra cost per metre of crossing a cell: 0 at comfort clearance or
  // more, proximity_cost at the hard clearance.
  double proximity_penalty(size_t cell) const { return penalty_by_code_[cached(cell)]; }
  // Cost of a step of length_m between neighbouring traversable cells a and
  // b (the mean penalty of its ends: the cost does not depend on direction).
  double step_cost(size_t a, size_t b, double length_m) const {
    return length_m * (1.0 + 0.5 * (proximity_penalty(a) + proximity_penalty(b)));
  }
  // Where the vehicle base stands on a floor cell (the floor is mid-cell).
  Eigen::Vector3d base_W(size_t cell) const { return map_.center_W(cell); }

  // Highest traversable floor cell in the column under p_W within max_drop_m,
  // else within radius_m horizontally (nearest first), else nullopt.
  std::optional<size_t> floor_near(const Eigen::Vector3d& p_W, double max_drop_m, double radius_m) const;
  // The same search over the columns' highest floor cells that accept holds for.
  std::optional<size_t> floor_near(const Eigen::Vector3d& p_W, double max_drop_m, double radius_m,
                                   const std::function<bool(size_t)>& accept) const;
  // Traversable floor within a cell above or below p_W's height, in its
  // column (a point of a straight edge between floor positions).
  std::optional<size_t> floor_under(const Eigen::Vector3d& p_W) const {
    const double res = map_.resolution_m();
    return floor_near(p_W + Eigen::Vector3d(0, 0, res), 2.0 * res, 0.0);
  }

  // True if the traversable cells connected to `cell` number at least
  // min_cells: tells the ground from islands (the tops of boxes and walls are
  // floor with free space above, but the vehicle cannot get onto them).
  bool on_ground_of_size(size_t cell, size_t min_cells) const;

  // Traversable neighbours of a traversable floor cell: f(neighbour, step length in m).
  template <class F>
  void for_each_neighbour(size_t cell, F&& f) const {
    for_each_neighbour_local(cell, [&](size_t n, double step_m, int64_t, int64_t, int64_t) { f(n, step_m); });
  }
  // The same, also passing the neighbour's local grid coordinates:
  // f(neighbour, step length in m, x, y, z).
  template <class F>
  void for_each_neighbour_local(size_t cell, F&& f) const;

 private:
  double compute_clearance(size_t cell) const;  // 0 if not traversable
  // The clearance of the centre (capped at the comfort clearance), 0 below the hard one.
  double centre_clearance(int64_t x, int64_t y, int64_t z, const Eigen::Vector2d& centre) const;
  // With subcell_search_m: the clearance of the centre from the extents of
  // the obstacle cells' returns, else the best of a point within
  // subcell_search_m of it; 0 if none keeps the hard clearance.
  double searched_clearance(int64_t x, int64_t y, int64_t z, const Eigen::Vector2d& centre) const;
  Eigen::AlignedBox2d without_noise(const Eigen::AlignedBox2d& extent) const;  // return_noise_m off each side
  bool supported(size_t cell) const;
  template <class Accept>
  std::optional<size_t> floor_near_if(const Eigen::Vector3d& p_W, double max_drop_m, double radius_m,
                                      const Accept& accept) const;
  bool unseen_column(int64_t x, int64_t y, int64_t z) const;
  static constexpr int kMinFloorNeighbours = 5;  // with unseen_supports
  bool compute_floor(size_t cell) const;
  uint8_t cached(size_t cell) const {
    uint8_t& c = cache_[cell];
    if (c == 0) c = compute_code(cell);
    return c;
  }
  uint8_t compute_code(size_t cell) const;
  bool is_known_floor(int64_t x, int64_t y, int64_t z) const;

  const OccupancyMap& map_;
  Config config_;
  int body_cells_;
  int fill_cells_;
  double clearance_m_;  // hard: footprint + safety margin
  double comfort_m_;    // footprint + comfort margin
  std::vector<std::array<int, 3>> disk_;  // {dx, dy, centre distance in mm}, nearest first, within comfort_m_
  // 0 unknown, 1 not traversable, 2 + clearance in cm (capped at comfort_m_).
  mutable std::vector<uint8_t> cache_;
  std::vector<size_t> blocked_columns_;  // sorted column indices (x + y * dims.x) of set_blocked
  mutable std::vector<uint8_t> floor_cache_;  // is_floor per cell: 0 unknown, 1 no, 2 yes
  void invalidate(const std::vector<size_t>& changed_cells);

  std::vector<size_t> noted_changes_;         // map cells changed since the last refresh()
  std::vector<size_t> floors_dropped_;        // scratch of invalidate(changed)
  mutable std::vector<uint32_t> bfs_stamp_;   // scratch of on_ground_of_size (generation stamps)
  // Column offsets {dx, dy} of floor_near's search within n cells, nearest
  // first and, at equal distance, in row order; indexed by n, built on demand.
  const std::vector<std::array<int, 2>>& disc_by_distance(int n) const;
  mutable std::vector<std::vector<std::array<int, 2>>> disc_by_distance_;
  mutable uint32_t bfs_generation_ = 0;
  std::array<double, 63> step_m_;         // step lengths by (dx, dy, dz) offset, |dz| <= 3
  std::array<double, 256> penalty_by_code_;  // proximity_penalty by cache_ code
};

template <class F>
void TraversabilityMap::for_each_neighbour_local(size_t cell, F&& f) const {
  const auto& g = map_.grid();
  const auto l = g.local(cell);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      // Prefer the same height, then one step up or down.
      for (int k = 0; k <= 2 * config_.max_step_cells; ++k) {
        const int dz = nearest_first_offset(k);
        if (!g.contains_local(l.x() + dx, l.y() + dy, l.z() + dz)) continue;
        const size_t n = g.index_of_local(l.x() + dx, l.y() + dy, l.z() + dz);
        if (is_traversable(n)) {
          f(n, step_m_[(dx + 1) + 3 * (dy + 1) + 9 * (dz + 3)], l.x() + dx, l.y() + dy, l.z() + dz);
          break;
        }
      }
    }
}

}  // namespace oto::perception
