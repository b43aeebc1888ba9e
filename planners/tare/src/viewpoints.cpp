#include "oto/planners/tare/viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "oto/perception/line_of_sight.hpp"

namespace oto::planners::tare {

void ViewpointConfig::validate() const {
  if (!(horizon_size_m > 0.0)) throw std::invalid_argument("horizon_size_m: must be > 0");
  if (!(lattice_resolution_m > 0.0 && lattice_resolution_m <= horizon_size_m))
    throw std::invalid_argument("lattice_resolution_m: must be in (0, horizon_size_m]");
  if (!(horizon_half_height_m > 0.0))
    throw std::invalid_argument("horizon_half_height_m: must be > 0");
  if (!(horizon_roll_fraction >= 0.0 && horizon_roll_fraction <= 0.5))
    throw std::invalid_argument("horizon_roll_fraction: must be in [0, 0.5]");
  if (!(vertical_fov_half_deg > 0.0 && vertical_fov_half_deg <= 90.0))
    throw std::invalid_argument("vertical_fov_half_deg: must be in (0, 90]");
  if (target_block_cells < 1) throw std::invalid_argument("target_block_cells: must be >= 1");
  if (!(min_clearance_m >= 0.0 && min_clearance_m <= 2.5))
    throw std::invalid_argument("min_clearance_m: must be in [0, 2.5]");
}

double ViewpointConfig::horizon_roll_step_m() const {
  if (horizon_roll_fraction == 0.0) return 0.0;
  const long cells = std::lround(horizon_size_m / lattice_resolution_m);
  return std::max(1L, static_cast<long>(std::floor(cells * horizon_roll_fraction))) * lattice_resolution_m;
}

namespace {

// The sensor model with its constants computed once by the caller.
struct SensorCone {
  double range_sq, min_range_sq, tan_fov;
  SensorCone(double range_m, const ViewpointConfig& config)
      : range_sq(range_m * range_m),
        min_range_sq(config.min_range_m * config.min_range_m),
        tan_fov(std::tan(config.vertical_fov_half_deg * std::numbers::pi / 180.0)) {}
  // Range and field of view only.
  bool covers(const Eigen::Vector3d& eye_W, const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d d = p_W - eye_W;
    const double dist_sq = d.squaredNorm();
    if (dist_sq > range_sq || dist_sq < min_range_sq) return false;
    // |elevation| <= fov  <=>  |dz| <= tan(fov) * horizontal distance.
    return std::abs(d.z()) <= tan_fov * d.head<2>().norm();
  }
  bool sees(const perception::OccupancyMap& map, const Eigen::Vector3d& eye_W,
            const Eigen::Vector3d& p_W) const {
    return covers(eye_W, p_W) && line_of_sight(map, eye_W, p_W);
  }
};

}  // namespace

bool sees(const perception::OccupancyMap& map, const Eigen::Vector3d& eye_W,
          const Eigen::Vector3d& p_W, double range_m, const ViewpointConfig& config) {
  return SensorCone(range_m, config).sees(map, eye_W, p_W);
}

namespace {

// Lattice candidates, aligned to multiples of the resolution in W so they do
// not drift with the robot; every reachable point joins out.lattice.
std::vector<Viewpoint> lattice_candidates(const perception::TraversabilityMap& trav,
                                          const perception::DistanceField& robot_field,
                                          const Eigen::Vector3d& robot_base_W,
                                          const Eigen::Vector2d& centre_W, const ViewpointConfig& config,
                                          LocalViewpoints& out) {
  const double half = 0.5 * config.horizon_size_m;
  const double res = config.lattice_resolution_m;
  const int n = static_cast<int>(std::floor(half / res));
  const double x0 = std::round(centre_W.x() / res) * res, y0 = std::round(centre_W.y() / res) * res;
  std::vector<Viewpoint> candidates;
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      const Eigen::Vector3d top(x0 + i * res, y0 + j * res,
                                robot_base_W.z() + config.horizon_half_height_m);
      // Snap to a floor cell within half a lattice step: a lattice point in a
      // narrow door often misses the door's few traversable columns.
      const auto floor = trav.floor_near(top, 2.0 * config.horizon_half_height_m, 0.5 * res);
      if (!floor) continue;
      const auto d = robot_field.distance_m(*floor);
      if (!d) continue;
      Viewpoint v;
      v.floor_cell = *floor;
      v.base_W = trav.base_W(*floor);
      v.path_distance_m = *d;
      v.lattice_node = static_cast<int>(out.lattice.size());
      out.lattice.push_back({v.floor_cell, v.base_W, i, j});
      // Every reachable point joins the graph; only those with room around
      // them are places to drive to (a goal against a wall makes the path
      // end hugging it, with no slack for the follower).
      if (trav.clearance_m(*floor) < config.min_clearance_m) continue;
      candidates.push_back(std::move(v));
    }
  out.lattice_half = n;
  return candidates;
}

// Each candidate's targets and gain. Candidates are bucketed by
// coverage-range cells and each target is tested against the candidates in
// the neighbouring buckets only.
void add_visible_targets(const perception::OccupancyMap& map, const SurfaceCoverage& coverage,
                         const ViewpointConfig& config, const std::vector<TargetBlock>& targets,
                         perception::BlockedSightCache* blocked, std::vector<Viewpoint>& candidates) {
  const double range = coverage.coverage_range_m();
  auto bucket = [&](const Eigen::Vector3d& p) {
    return std::make_pair(static_cast<int64_t>(std::floor(p.x() / range)),
                          static_cast<int64_t>(std::floor(p.y() / range)));
  };
  struct PairHash {
    size_t operator()(const std::pair<int64_t, int64_t>& k) const {
      return std::hash<int64_t>()(k.first * 1000003 + k.second);
    }
  };
  std::unordered_map<std::pair<int64_t, int64_t>, std::vector<int>, PairHash> buckets;
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c)
    buckets[bucket(candidates[c].base_W)].push_back(c);
  const Eigen::Vector3d eye(0, 0, config.sensor_height_m);
  const SensorCone cone(range, config);
  // Line of sight, or the last cycle's blocker if it is still occupied.
  auto in_sight = [&](const Viewpoint& v, const TargetBlock& target) {
    if (blocked) {
      const auto b = blocked->blocker(v.floor_cell, target.cell);
      if (b && map.state(*b) == perception::CellState::kOccupied) {
        blocked->note(v.floor_cell, target.cell, *b);
        return false;
      }
    }
    const auto b = first_blocking_cell(map, v.base_W + eye, target.position_W);
    if (b && blocked) blocked->note(v.floor_cell, target.cell, *b);
    return !b;
  };
  for (int t = 0; t < static_cast<int>(targets.size()); ++t) {
    const auto [bx, by] = bucket(targets[t].position_W);
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dx = -1; dx <= 1; ++dx) {
        const auto it = buckets.find({bx + dx, by + dy});
        if (it == buckets.end()) continue;
        for (int c : it->second) {
          Viewpoint& v = candidates[c];
          if (!cone.covers(v.base_W + eye, targets[t].position_W) || !in_sight(v, targets[t])) continue;
          v.targets.push_back(t);
          v.gain += targets[t].weight;
        }
      }
  }
  if (blocked) blocked->next_cycle();
}

}  // namespace

LocalViewpoints build_viewpoints(const perception::TraversabilityMap& trav,
                                 const SurfaceCoverage& coverage,
                                 const std::vector<size_t>& frontier_cells,
                                 const perception::DistanceField& robot_field,
                                 const Eigen::Vector3d& robot_base_W,
                                 const Eigen::Vector2d& horizon_centre_W, const ViewpointConfig& config,
                                 perception::BlockedSightCache* blocked) {
  config.validate();
  const perception::OccupancyMap& map = trav.map();
  LocalViewpoints out;
  const double half = 0.5 * config.horizon_size_m;
  const Eigen::Vector3d extent(half, half, config.horizon_half_height_m + 2.5);
  const Eigen::Vector3d centre_W(horizon_centre_W.x(), horizon_centre_W.y(), robot_base_W.z());
  out.horizon_W = Eigen::AlignedBox3d(centre_W - extent, centre_W + extent);
  out.targets =
      collect_targets(map, coverage, frontier_cells, out.horizon_W, config.target_block_cells);
  std::vector<Viewpoint> candidates =
      lattice_candidates(trav, robot_field, robot_base_W, horizon_centre_W, config, out);
  out.num_candidates = candidates.size();
  add_visible_targets(map, coverage, config, out.targets, blocked, candidates);
  for (auto& v : candidates)
    if (!v.targets.empty()) {
      std::sort(v.targets.begin(), v.targets.end());
      out.viewpoints.push_back(std::move(v));
    }
  return out;
}

}  // namespace oto::planners::tare
