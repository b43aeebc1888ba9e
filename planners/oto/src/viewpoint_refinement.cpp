#include "oto/planners/oto/viewpoint_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "oto/perception/line_of_sight.hpp"

namespace oto::planners::oto {

void RefinementConfig::validate() const {
  if (!(radius_m > 0.0) || !std::isfinite(radius_m))
    throw std::invalid_argument("radius_m: must be > 0");
  if (!(max_level_diff_m > 0.0)) throw std::invalid_argument("max_level_diff_m: must be > 0");
  if (!(min_seen_fraction >= 0.0 && min_seen_fraction <= 1.0))
    throw std::invalid_argument("min_seen_fraction: must be in [0, 1]");
}

namespace {

constexpr size_t kMutualChecks = 8;  // seed + the 7 members nearest it

// The reachable lattice node nearest p_W on its level, or -1.
int nearest_node(const tare::LocalViewpoints& local, const perception::DistanceField& field,
                 const Eigen::Vector3d& p_W, double max_level_diff_m) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int n = 0; n < static_cast<int>(local.lattice.size()); ++n) {
    const tare::LatticeNode& node = local.lattice[n];
    if (std::abs(node.base_W.z() - p_W.z()) > max_level_diff_m) continue;
    const double d = (node.base_W - p_W).head<2>().squaredNorm();
    if (d < best_d && field.distance_m(node.floor_cell)) {
      best_d = d;
      best = n;
    }
  }
  return best;
}

// Merges the members the centroid at `node` sees enough of; returns false
// (and leaves `members` empty) when fewer than two qualify.
bool merge(const tare::LocalViewpoints& local, const perception::OccupancyMap& map,
           const tare::LatticeNode& node, double path_distance_m, const RefinementConfig& config,
           const tare::ViewpointConfig& view, double range_m, std::vector<int>& members,
           tare::Viewpoint& merged) {
  const Eigen::Vector3d eye = node.base_W + Eigen::Vector3d(0, 0, view.sensor_height_m);
  std::vector<int> taken, targets;
  double member_gain = 0.0;
  for (int m : members) {
    const tare::Viewpoint& vm = local.viewpoints[m];
    std::vector<int> seen;
    double seen_weight = 0.0;
    for (int t : vm.targets)
      if (sees(map, eye, local.targets[t].position_W, range_m, view)) {
        seen.push_back(t);
        seen_weight += local.targets[t].weight;
      }
    if (seen_weight < config.min_seen_fraction * vm.gain) continue;
    taken.push_back(m);
    targets.insert(targets.end(), seen.begin(), seen.end());
    member_gain += vm.gain;
  }
  members.swap(taken);
  if (members.size() < 2) {
    members.clear();
    return false;
  }
  merged = tare::Viewpoint{};
  merged.floor_cell = node.floor_cell;
  merged.base_W = node.base_W;
  merged.path_distance_m = path_distance_m;
  merged.members = 0;
  for (int m : members) merged.members += local.viewpoints[m].members;
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  merged.targets = std::move(targets);
  for (int t : merged.targets) merged.gain += local.targets[t].weight;
  const double mean_gain = member_gain / static_cast<double>(members.size());
  merged.rank_scale = merged.gain > 0.0 ? std::min(1.0, mean_gain / merged.gain) : 1.0;
  return true;
}

}  // namespace

RefinementStats refine_viewpoints(tare::LocalViewpoints& local, const perception::OccupancyMap& map,
                                  const perception::DistanceField& robot_field,
                                  const RefinementConfig& config, const tare::ViewpointConfig& view,
                                  double range_m) {
  config.validate();
  const std::vector<tare::Viewpoint>& in = local.viewpoints;
  std::vector<int> order(in.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return in[a].gain > in[b].gain; });
  const Eigen::Vector3d up(0, 0, view.sensor_height_m);
  const double r2 = config.radius_m * config.radius_m;

  std::vector<char> taken(in.size(), 0);
  std::vector<tare::Viewpoint> out;
  RefinementStats stats;
  for (int i : order) {
    if (taken[i]) continue;
    taken[i] = 1;
    // Candidates nearest first, so the cluster grows outward from v_i.
    std::vector<std::pair<double, int>> near;
    for (int j = 0; j < static_cast<int>(in.size()); ++j) {
      if (taken[j] || std::abs(in[j].base_W.z() - in[i].base_W.z()) > config.max_level_diff_m)
        continue;
      const double d2 = (in[j].base_W - in[i].base_W).squaredNorm();
      if (d2 <= r2) near.emplace_back(d2, j);
    }
    std::sort(near.begin(), near.end());
    std::vector<int> cluster{i};
    for (const auto& [d2, j] : near) {
      // Unobstructed: j sees the seed and the members nearest to it (a
      // bounded check; the centroid's own view is checked in merge()).
      const size_t checked = std::min(cluster.size(), kMutualChecks);
      const bool unobstructed = std::all_of(cluster.begin(), cluster.begin() + checked, [&](int m) {
        return line_of_sight(map, in[m].base_W + up, in[j].base_W + up, 0);
      });
      if (unobstructed) cluster.push_back(j);
    }
    if (cluster.size() == 1) {
      out.push_back(in[i]);
      continue;
    }
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int m : cluster) centroid += in[m].base_W;
    centroid /= static_cast<double>(cluster.size());
    const int node = nearest_node(local, robot_field, centroid, config.max_level_diff_m);
    tare::Viewpoint merged;
    if (node < 0 || !merge(local, map, local.lattice[node],
                           *robot_field.distance_m(local.lattice[node].floor_cell), config, view,
                           range_m, cluster, merged)) {
      out.push_back(in[i]);  // the others stay available to later clusters
      continue;
    }
    for (int m : cluster) taken[m] = 1;
    merged.lattice_node = node;
    out.push_back(std::move(merged));
    ++stats.clusters;
    stats.merged_members += cluster.size();
  }
  local.viewpoints.swap(out);
  return stats;
}

}  // namespace oto::planners::oto
