#include "oto/perception/traversability.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <stdexcept>

namespace oto::perception {

void TraversabilityMap::Config::validate() const {
  if (!(body_height_m > 0.0 && body_height_m < 10.0)) throw std::invalid_argument("body_height_m: must be in (0, 10)");
  if (!(footprint_radius_m > 0.0)) throw std::invalid_argument("footprint_radius_m: must be > 0");
  if (!(safety_margin_m >= 0.0)) throw std::invalid_argument("safety_margin_m: must be >= 0");
  if (!(comfort_margin_m >= safety_margin_m && footprint_radius_m + comfort_margin_m <= 2.5))
    throw std::invalid_argument("comfort_margin_m: must be >= safety_margin_m, footprint + margin <= 2.5 m");
  if (!(proximity_cost >= 0.0 && proximity_cost <= 100.0))
    throw std::invalid_argument("proximity_cost: must be in [0, 100]");
  if (max_step_cells < 0 || max_step_cells > 3) throw std::invalid_argument("max_step_cells: must be in [0, 3]");
  if (!(floor_fill_m >= 0.0 && floor_fill_m <= 10.0)) throw std::invalid_argument("floor_fill_m: must be in [0, 10]");
  // Points a shifted body could touch must lie in the columns a map change
  // invalidates (within the comfort clearance of the centre).
  if (!(subcell_search_m >= 0.0 && subcell_search_m <= comfort_margin_m - safety_margin_m))
    throw std::invalid_argument("subcell_search_m: must be in [0, comfort_margin_m - safety_margin_m]");
  if (!(return_noise_m >= 0.0 && return_noise_m <= 0.1)) throw std::invalid_argument("return_noise_m: must be in [0, 0.1]");
}

TraversabilityMap::TraversabilityMap(const OccupancyMap& map, const Config& config)
    : map_(map), config_(config) {
  config_.validate();
  const double res = map.resolution_m();
  body_cells_ = std::max(1, static_cast<int>(std::ceil(config_.body_height_m / res - 1e-9)));
  // Cells that can hold a surface point within the clearance radius of the
  // column centre (the exact distance is checked against the surface point).
  clearance_m_ = config_.footprint_radius_m + config_.safety_margin_m;
  comfort_m_ = config_.footprint_radius_m + config_.comfort_margin_m;
  const double r = comfort_m_ / res + 0.5 * std::sqrt(2.0);
  const int n = static_cast<int>(std::ceil(r));
  for (int dy = -n; dy <= n; ++dy)
    for (int dx = -n; dx <= n; ++dx)
      if (dx * dx + dy * dy <= r * r)
        disk_.push_back({dx, dy, static_cast<int>(std::lround(1e3 * res * std::hypot(dx, dy)))});
  std::stable_sort(disk_.begin(), disk_.end(), [](const auto& a, const auto& b) { return a[2] < b[2]; });
  cache_.assign(map.grid().size(), 0);
  floor_cache_.assign(map.grid().size(), 0);
  fill_cells_ = static_cast<int>(std::ceil(config_.floor_fill_m / res));
  for (int dz = -3; dz <= 3; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        step_m_[(dx + 1) + 3 * (dy + 1) + 9 * (dz + 3)] = res * std::sqrt(dx * dx + dy * dy + dz * dz);
  // The penalty depends on the cell only through its cache code (clearance
  // in cm): a table makes the A* inner loop a lookup.
  const double span = comfort_m_ - clearance_m_;
  for (int code = 0; code < 256; ++code) {
    const double clearance = code >= 2 ? 0.01 * (code - 2) : 0.0;
    penalty_by_code_[code] =
        span <= 0.0 ? 0.0 : config_.proximity_cost * std::clamp((comfort_m_ - clearance) / span, 0.0, 1.0);
  }
}

void TraversabilityMap::invalidate() {
  std::fill(cache_.begin(), cache_.end(), 0);
  std::fill(floor_cache_.begin(), floor_cache_.end(), 0);
}

void TraversabilityMap::note_last_insert() {
  noted_changes_.insert(noted_changes_.end(), map_.last_changes().begin(), map_.last_changes().end());
  noted_changes_.insert(noted_changes_.end(), map_.surface_changes().begin(), map_.surface_changes().end());
  if (config_.subcell_search_m > 0.0)
    noted_changes_.insert(noted_changes_.end(), map_.extent_changes().begin(), map_.extent_changes().end());
}

void TraversabilityMap::refresh() {
  invalidate(noted_changes_);
  noted_changes_.clear();
}

void TraversabilityMap::invalidate(const std::vector<size_t>& changed_cells) {
  // The read sets, inverted. compute_floor(c) reads layers z-1..z+2 of c's
  // column and of the columns up to fill_cells_ away along x and along y;
  // compute_clearance(c) reads is_floor(c), the floors of its 8 neighbours
  // (support, max_step_cells up or down) and the states and surface points of
  // the disk_ columns from 1 + max_step_cells to body_cells_ above c.
  const auto& g = map_.grid();
  floors_dropped_.clear();
  auto drop_floor = [&](int64_t x, int64_t y, int64_t z) {
    if (!g.contains_local(x, y, z)) return;
    const size_t i = g.index_of_local(x, y, z);
    if (floor_cache_[i] == 0) return;  // never computed: nothing cached read it
    floor_cache_[i] = 0;
    floors_dropped_.push_back(i);
  };
  auto drop_clearance = [&](int64_t x, int64_t y, int64_t z) {
    if (g.contains_local(x, y, z)) cache_[g.index_of_local(x, y, z)] = 0;
  };
  for (size_t cell : changed_cells) {
    const auto l = g.local(cell);
    for (int64_t z = l.z() - 2; z <= l.z() + 1; ++z)
      for (int k = -fill_cells_; k <= fill_cells_; ++k) {
        drop_floor(l.x() + k, l.y(), z);
        if (k != 0) drop_floor(l.x(), l.y() + k, z);
      }
    for (const auto& d : disk_)
      for (int dz = 1 + config_.max_step_cells; dz <= body_cells_; ++dz)
        drop_clearance(l.x() - d[0], l.y() - d[1], l.z() - dz);
  }
  const int ms = config_.max_step_cells;
  for (size_t cell : floors_dropped_) {
    const auto l = g.local(cell);
    for (int dz = -ms; dz <= ms; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) drop_clearance(l.x() + dx, l.y() + dy, l.z() + dz);
  }
}

bool TraversabilityMap::is_known_floor(int64_t x, int64_t y, int64_t z) const {
  return map_.state_local(x, y, z) == CellState::kOccupied && map_.state_local(x, y, z + 1) == CellState::kFree;
}

bool TraversabilityMap::is_floor(size_t cell) const {
  uint8_t& c = floor_cache_[cell];
  if (c == 0) c = compute_floor(cell) ? 2 : 1;
  return c == 2;
}

bool TraversabilityMap::compute_floor(size_t cell) const {
  const auto l = map_.grid().local(cell);
  const CellState s = map_.state(cell);
  if (s == CellState::kOccupied) return map_.state_local(l.x(), l.y(), l.z() + 1) == CellState::kFree;
  if (map_.state_local(l.x(), l.y(), l.z() + 1) == CellState::kOccupied) return false;
  // A cell without a return between floor cells of the same layer counts as
  // floor: the LiDAR leaves a blind disc around the vehicle (the -15° beam
  // meets the floor 2.8 m out), sees floors in rings, and its grazing rays
  // cross the top of floor cells before they hit the floor further on, which
  // marks those cells free. Known floor must lie within fill_cells on both
  // sides along x or along y (interpolate, never extrapolate), and the cell
  // below must not be free: where rays went down through the layer there is
  // a real opening (a deck edge, a ramp well).
  auto drop = [&](int64_t x, int64_t y) {
    return map_.state_local(x, y, l.z()) == CellState::kFree && map_.state_local(x, y, l.z() - 1) == CellState::kFree;
  };
  if (drop(l.x(), l.y())) return false;
  // On a ramp the rings leave gaps whose far side is a layer up or down
  // (ramp_0 of the garage: a 2.4 m gap between floor at z and at z + 1 kept
  // GBP at its foot). An unseen cell under known free air, with nothing
  // known below it, is floor when known floor of its layer lies on one side
  // and known floor a layer up or down on the other.
  const bool may_slope = s == CellState::kUnknown && map_.state_local(l.x(), l.y(), l.z() + 1) == CellState::kFree &&
                         map_.state_local(l.x(), l.y(), l.z() - 1) == CellState::kUnknown;
  // The layer offset (0, +1, -1) of the first known floor along (dx, dy).
  auto floor_along = [&](int dx, int dy) -> std::optional<int> {
    for (int k = 1; k <= fill_cells_; ++k) {
      const int64_t x = l.x() + dx * k, y = l.y() + dy * k;
      if (is_known_floor(x, y, l.z())) return 0;
      if (may_slope && is_known_floor(x, y, l.z() + 1)) return 1;
      if (may_slope && is_known_floor(x, y, l.z() - 1)) return -1;
      if (drop(x, y)) return std::nullopt;
    }
    return std::nullopt;
  };
  auto bridged = [&](int dx, int dy) {
    const auto a = floor_along(dx, dy), b = floor_along(-dx, -dy);
    return a && b && (*a == 0 || *b == 0);
  };
  return bridged(1, 0) || bridged(0, 1);
}

void TraversabilityMap::set_blocked(const std::vector<Eigen::Vector3d>& places_W, double radius_m) {
  const auto& g = map_.grid();
  const int64_t nx = g.dims().x(), ny = g.dims().y(), nz = g.dims().z();
  std::vector<size_t> columns;
  const auto n = static_cast<int64_t>(std::ceil(radius_m / map_.resolution_m()));
  for (const Eigen::Vector3d& p : places_W) {
    const auto l = map_.local_W(p);
    for (int64_t dy = -n; dy <= n; ++dy)
      for (int64_t dx = -n; dx <= n; ++dx) {
        const int64_t x = l.x() + dx, y = l.y() + dy;
        if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
        const Eigen::Vector2d centre = map_.center_W(g.index_of_local(x, y, 0)).head<2>();
        if ((centre - p.head<2>()).norm() <= radius_m + 0.5 * map_.resolution_m())
          columns.push_back(static_cast<size_t>(x + y * nx));
      }
  }
  std::sort(columns.begin(), columns.end());
  columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
  if (columns == blocked_columns_) return;
  std::vector<size_t> changed;
  std::set_symmetric_difference(columns.begin(), columns.end(), blocked_columns_.begin(), blocked_columns_.end(),
                                std::back_inserter(changed));
  blocked_columns_ = std::move(columns);
  for (size_t c : changed)
    for (int64_t z = 0; z < nz; ++z) cache_[g.index_of_local(static_cast<int64_t>(c) % nx, static_cast<int64_t>(c) / nx, z)] = 0;
}

uint8_t TraversabilityMap::compute_code(size_t cell) const {
  if (!blocked_columns_.empty()) {
    const auto l = map_.grid().local(cell);
    const auto column = static_cast<size_t>(l.x() + l.y() * map_.grid().dims().x());
    if (std::binary_search(blocked_columns_.begin(), blocked_columns_.end(), column)) return 1;
  }
  const double clearance = compute_clearance(cell);
  return clearance > 0.0 ? static_cast<uint8_t>(2 + std::lround(100.0 * clearance)) : 1;
}

double TraversabilityMap::clearance_m(size_t cell) const {
  const uint8_t c = cached(cell);
  return c >= 2 ? 0.01 * (c - 2) : 0.0;
}


bool TraversabilityMap::unseen_column(int64_t x, int64_t y, int64_t z) const {
  // No free space seen from a step below the level to a step above it: the
  // floor there may have been hit (a return at a door's far corner) but what
  // stands on it is unknown.
  for (int dz = -config_.max_step_cells; dz <= config_.max_step_cells + 1; ++dz) {
    const CellState s = map_.state_local(x, y, z + dz);
    if (s == CellState::kFree || (dz > 0 && s != CellState::kUnknown)) return false;
  }
  return true;
}

bool TraversabilityMap::supported(size_t cell) const {
  // The footprint must stand on floor all round, not on the top of a wall:
  // every 8-neighbour has floor at the same height or a step up or down
  // (or, if support_under_obstacles, ground under an obstacle level with it)
  // (the nearest to the cell's height counts). And the floor round it spans
  // at most one step: a stray hit at a box's corner, one cell up, is floor
  // between the ground and the box top, a step below and above it, and
  // would make a staircase onto a crate.
  // A ramp of up to 26° rises less than a cell over the 3 x 3 cells.
  const auto l = map_.grid().local(cell);
  const auto& g = map_.grid();
  int lowest = 0, highest = 0, unseen = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      std::optional<int> found;
      for (int k = 0; k <= 2 * config_.max_step_cells && !found; ++k) {
        const int dz = nearest_first_offset(k);
        if (g.contains_local(l.x() + dx, l.y() + dy, l.z() + dz) &&
            is_floor(g.index_of_local(l.x() + dx, l.y() + dy, l.z() + dz)))
          found = dz;
      }
      // The ground a wall or a box stands on: level with the cell, under an
      // obstacle (which the clearance test judges).
      if (!found && config_.support_under_obstacles &&
          map_.state_local(l.x() + dx, l.y() + dy, l.z()) == CellState::kOccupied &&
          map_.state_local(l.x() + dx, l.y() + dy, l.z() + 1) == CellState::kOccupied)
        found = 0;
      if (!found && config_.unseen_supports && unseen_column(l.x() + dx, l.y() + dy, l.z())) {
        ++unseen;
        continue;
      }
      if (!found) return false;
      lowest = std::min(lowest, *found);
      highest = std::max(highest, *found);
    }
  return 8 - unseen >= kMinFloorNeighbours && highest - lowest <= config_.max_step_cells;
}

double TraversabilityMap::compute_clearance(size_t cell) const {
  if (!is_floor(cell)) return 0.0;
  const auto l = map_.grid().local(cell);
  const Eigen::Vector2d centre = map_.center_W(cell).head<2>();
  const double clearance = config_.subcell_search_m > 0.0 ? searched_clearance(l.x(), l.y(), l.z(), centre)
                                                         : centre_clearance(l.x(), l.y(), l.z(), centre);
  if (clearance <= 0.0) return 0.0;
  if (config_.require_support && !supported(cell)) return 0.0;
  return std::max(clearance, 0.01);  // traversable cells never read as 0
}

double TraversabilityMap::centre_clearance(int64_t x0, int64_t y0, int64_t z0, const Eigen::Vector2d& centre) const {
  // Occupied cells up to one step above the floor are ground (a ramp rising
  // into the next layer, a kerb); above that they are obstacles.
  const auto& g = map_.grid();
  double nearest = comfort_m_;
  const double half_diag = 0.5 * std::sqrt(2.0) * map_.resolution_m();
  // disk_ is sorted by distance: stop once no column can hold a closer point.
  for (const auto& d : disk_) {
    if (d[2] * 1e-3 - half_diag >= nearest) break;
    for (int dz = 1 + config_.max_step_cells; dz <= body_cells_; ++dz) {
      const int64_t x = x0 + d[0], y = y0 + d[1], z = z0 + dz;
      if (map_.state_local(x, y, z) != CellState::kOccupied) continue;
      const double dist = (map_.surface_W(g.index_of_local(x, y, z)).head<2>() - centre).norm();
      if (dist < clearance_m_) return 0.0;
      nearest = std::min(nearest, dist);
    }
  }
  return nearest;
}

Eigen::AlignedBox2d TraversabilityMap::without_noise(const Eigen::AlignedBox2d& extent) const {
  // Shrunk on each side, to no less than its middle along each axis.
  const Eigen::Vector2d mid = extent.center();
  const Eigen::Vector2d lo = extent.min().array() + config_.return_noise_m;
  const Eigen::Vector2d hi = extent.max().array() - config_.return_noise_m;
  return Eigen::AlignedBox2d(lo.cwiseMin(mid), hi.cwiseMax(mid));
}

double TraversabilityMap::searched_clearance(int64_t x0, int64_t y0, int64_t z0, const Eigen::Vector2d& centre) const {
  // Every obstacle within the comfort clearance of the centre (disk_), as
  // the extent of its cell's returns.
  const auto& g = map_.grid();
  std::vector<Eigen::AlignedBox2d> obstacles;
  for (const auto& d : disk_)
    for (int dz = 1 + config_.max_step_cells; dz <= body_cells_; ++dz) {
      const int64_t x = x0 + d[0], y = y0 + d[1], z = z0 + dz;
      if (map_.state_local(x, y, z) == CellState::kOccupied)
        obstacles.push_back(without_noise(map_.hits_extent_W(g.index_of_local(x, y, z))));
    }
  const auto clearance_at = [&](const Eigen::Vector2d& p) {
    double nearest = comfort_m_;
    for (const Eigen::AlignedBox2d& box : obstacles) nearest = std::min(nearest, std::sqrt(box.squaredExteriorDistance(p)));
    return nearest;
  };
  const double at_centre = clearance_at(centre);
  if (at_centre >= clearance_m_) return at_centre;
  // The best point of a 5 cm lattice within subcell_search_m, then of a
  // 1 cm one round it: a door's middle lies anywhere between lattice points.
  double best = 0.0;
  Eigen::Vector2d best_offset = Eigen::Vector2d::Zero();
  const auto search = [&](const Eigen::Vector2d& around, double step_m, int n) {
    for (int iy = -n; iy <= n; ++iy)
      for (int ix = -n; ix <= n; ++ix) {
        const Eigen::Vector2d offset = around + step_m * Eigen::Vector2d(ix, iy);
        if (offset.norm() > config_.subcell_search_m + 1e-9) continue;
        const double c = clearance_at(centre + offset);
        if (c > best) best = c, best_offset = offset;
      }
  };
  constexpr double kStep_m = 0.05, kFineStep_m = 0.01;
  search(Eigen::Vector2d::Zero(), kStep_m, static_cast<int>(std::floor(config_.subcell_search_m / kStep_m + 1e-9)));
  if (best < clearance_m_ && best > 0.0) search(best_offset, kFineStep_m, 4);
  return best >= clearance_m_ ? best : 0.0;
}

bool TraversabilityMap::on_ground_of_size(size_t cell, size_t min_cells) const {
  if (!is_traversable(cell)) return false;
  if (bfs_stamp_.size() != cache_.size()) bfs_stamp_.assign(cache_.size(), 0);
  if (++bfs_generation_ == 0) {  // wrapped: clear the stamps once
    std::fill(bfs_stamp_.begin(), bfs_stamp_.end(), 0);
    bfs_generation_ = 1;
  }
  std::vector<size_t> queue{cell};
  bfs_stamp_[cell] = bfs_generation_;
  for (size_t head = 0; head < queue.size() && queue.size() < min_cells; ++head)
    for_each_neighbour(queue[head], [&](size_t n, double) {
      if (bfs_stamp_[n] == bfs_generation_) return;
      bfs_stamp_[n] = bfs_generation_;
      queue.push_back(n);
    });
  return queue.size() >= min_cells;
}

// Both searches of floor_near: the plain one's always-true filter inlines
// (it is asked for every viewpoint and goal).
template <class Accept>
std::optional<size_t> TraversabilityMap::floor_near_if(const Eigen::Vector3d& p_W, double max_drop_m, double radius_m,
                                                       const Accept& accept) const {
  const auto& g = map_.grid();
  const auto l = map_.local_W(p_W);
  const auto drop = static_cast<int64_t>(std::ceil(max_drop_m / map_.resolution_m()));
  auto column = [&](int64_t x, int64_t y) -> std::optional<size_t> {
    for (int64_t z = l.z(); z >= l.z() - drop; --z) {
      if (!g.contains_local(x, y, z)) continue;
      const size_t cell = g.index_of_local(x, y, z);
      if (is_traversable(cell)) return accept(cell) ? std::optional<size_t>(cell) : std::nullopt;
    }
    return std::nullopt;
  };
  if (auto c = column(l.x(), l.y())) return c;
  const auto n = static_cast<int>(std::ceil(radius_m / map_.resolution_m()));
  if (n <= 0) return std::nullopt;
  for (const auto& [dx, dy] : disc_by_distance(n))
    if (auto c = column(l.x() + dx, l.y() + dy)) return c;
  return std::nullopt;
}

std::optional<size_t> TraversabilityMap::floor_near(const Eigen::Vector3d& p_W, double max_drop_m,
                                                    double radius_m) const {
  return floor_near_if(p_W, max_drop_m, radius_m, [](size_t) { return true; });
}

std::optional<size_t> TraversabilityMap::floor_near(const Eigen::Vector3d& p_W, double max_drop_m, double radius_m,
                                                    const std::function<bool(size_t)>& accept) const {
  return floor_near_if(p_W, max_drop_m, radius_m, accept);
}

const std::vector<std::array<int, 2>>& TraversabilityMap::disc_by_distance(int n) const {
  if (static_cast<size_t>(n) >= disc_by_distance_.size()) disc_by_distance_.resize(n + 1);
  std::vector<std::array<int, 2>>& disc = disc_by_distance_[n];
  if (disc.empty()) {
    for (int dy = -n; dy <= n; ++dy)
      for (int dx = -n; dx <= n; ++dx)
        if (const int d2 = dx * dx + dy * dy; d2 > 0 && d2 <= n * n) disc.push_back({dx, dy});
    // Stable: equal distances keep row order (dy, then dx), the tie-break of
    // a scan over the square that keeps the first nearest column.
    std::stable_sort(disc.begin(), disc.end(), [](const auto& a, const auto& b) {
      return a[0] * a[0] + a[1] * a[1] < b[0] * b[0] + b[1] * b[1];
    });
  }
  return disc;
}

}  // namespace oto::perception
