#include "oto/planners/nearest_frontier/nearest_frontier.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "oto/core/wall_clock.hpp"
#include "oto/perception/frontier.hpp"
#include "oto/perception/graph_search.hpp"
#include "oto/perception/roadmap.hpp"

namespace oto::planners::nearest_frontier {

namespace {

// String pulling: from each point, the farthest of the next 40 grid points
// reachable in a straight line over traversable cells.
Path pulled(const perception::TraversabilityMap& trav, const std::vector<size_t>& cells) {
  Path path;
  if (cells.empty()) return path;
  std::vector<Eigen::Vector3d> pts;
  for (size_t c : cells) pts.push_back(trav.base_W(c));
  path.waypoints_W.push_back(pts[0]);
  for (size_t i = 0; i + 1 < pts.size();) {
    size_t j = std::min(pts.size() - 1, i + 40);
    while (j > i + 1 && !perception::straight_traversable(trav, pts[i], pts[j])) --j;
    path.waypoints_W.push_back(pts[j]);
    i = j;
  }
  return path;
}

}  // namespace

void NearestFrontierPlanner::Config::validate() const {
  map.validate();
  traversability.validate();
  auto check = [](bool ok, const char* field, const char* reason) {
    if (!ok) throw std::invalid_argument(std::string(field) + ": " + reason);
  };
  check(sensor_height_m > 0.0, "sensor_height_m", "must be > 0");
  check(window_m > 2.0 * map.resolution_m, "window_m", "must exceed two map cells");
  check(min_cluster_cells >= 1, "min_cluster_cells", "must be >= 1");
  check(goal_radius_m > 0.0, "goal_radius_m", "must be > 0");
  check(visited_radius_m >= 0.0, "visited_radius_m", "must be >= 0");
}

NearestFrontierPlanner::NearestFrontierPlanner(const Config& config, const Pose2_5& start)
    : config_(config),
      map_((config.validate(), perception::OccupancyMap::for_start(config.map, start.position_W.z()))),
      trav_(map_, config.traversability) {}

void NearestFrontierPlanner::add_scan(const Scan& scan) {
  map_.insert_from_vehicle(scan, config_.sensor_height_m, config_.traversability.footprint_radius_m,
                           config_.traversability.body_height_m);
  trav_.note_last_insert();
}

PlanResult NearestFrontierPlanner::plan(const Pose2_5& robot, double) {
  const auto t0 = WallClock::now();
  PlanResult result;
  trav_.refresh();
  const Eigen::Vector3d base = robot.position_W;
  const auto root = trav_.floor_near(base + Eigen::Vector3d(0, 0, 0.2), 1.0, 1.0);
  if (!root) {
    result.mode = "no_floor";  // the footprint marks the floor with the next scan
    result.set("total_ms", ms_since(t0), 3);
    return result;
  }
  visited_goals_W_.push_back(base);  // where a goal was reached (or the start)
  const double h = 0.5 * config_.window_m;
  const Eigen::AlignedBox3d window(base - Eigen::Vector3d(h, h, h), base + Eigen::Vector3d(h, h, h));
  const std::vector<size_t> frontiers = perception::FullFrontierDetector().detect(map_, window);
  const auto clusters = perception::cluster_frontiers(map_, frontiers, config_.min_cluster_cells);
  const perception::DistanceField field(trav_, *root, config_.window_m);
  std::optional<size_t> best;
  double best_m = std::numeric_limits<double>::infinity();
  // Each cluster is driven to at the floor closest to one of its cells (a
  // frontier can hang at the top of a wall, above the floor it leads to).
  for (const perception::FrontierCluster& c : clusters) {
    const size_t step = std::max<size_t>(1, c.cells.size() / 16);
    for (size_t k = 0; k < c.cells.size(); k += step) {
      const Eigen::Vector3d p_W = map_.center_W(c.cells[k]);
      const auto goal = trav_.floor_near(p_W + Eigen::Vector3d(0, 0, 0.2), 3.0, config_.goal_radius_m);
      if (!goal) continue;
      const auto d = field.distance_m(*goal);
      if (!d || *d >= best_m) continue;
      const Eigen::Vector3d goal_W = trav_.base_W(*goal);
      bool visited = false;
      for (const auto& v : visited_goals_W_) visited = visited || (v - goal_W).norm() <= config_.visited_radius_m;
      if (visited) continue;
      best_m = *d;
      best = goal;
    }
  }
  result.set("frontier_cells", static_cast<double>(frontiers.size()));
  result.set("clusters", static_cast<double>(clusters.size()));
  if (!best) {
    result.status = PlanStatus::kDone;  // no frontier the robot can get to
    result.mode = "done";
  } else if (const auto grid = field.path_to(*best)) {
    result.path = pulled(trav_, grid->cells);
    result.mode = "frontier";
    result.set("goal_distance_m", best_m, 2);
  }
  result.set("total_ms", ms_since(t0), 3);
  return result;
}

}  // namespace oto::planners::nearest_frontier
