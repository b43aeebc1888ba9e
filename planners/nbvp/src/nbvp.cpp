#include "oto/planners/nbvp/nbvp.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "oto/core/wall_clock.hpp"
#include "oto/planners/sampling/ground_edges.hpp"
#include "oto/planners/sampling/ground_path.hpp"
#include "oto/planners/sampling/ground_sampler.hpp"
#include "oto/planners/sampling/sampling_config.hpp"

namespace oto::planners::nbvp {

using sampling::edge_traversable;
using sampling::steer;
using sampling::polyline_prefix;
using sampling::drive_path;
using sampling::start_at_robot;

namespace {

using Clock = WallClock;

}  // namespace

void NbvpPlanner::Config::validate() const {
  sampling::detail::validate_sampling_planner(map, traversability, gain, max_edge_m);
  if (!(degressive_coeff_per_m >= 0.0 && degressive_coeff_per_m <= 10.0))
    throw std::invalid_argument("degressive_coeff_per_m: must be in [0, 10]");
  if (initial_nodes < 1) throw std::invalid_argument("initial_nodes: must be >= 1");
  if (cutoff_nodes < initial_nodes)
    throw std::invalid_argument("cutoff_nodes: must be >= initial_nodes");
  if (max_failures_per_node < 1) throw std::invalid_argument("max_failures_per_node: must be >= 1");
  if (!(zero_gain_m3 >= 0.0)) throw std::invalid_argument("zero_gain_m3: must be >= 0");
  if (done_after_cycles < 1) throw std::invalid_argument("done_after_cycles: must be >= 1");
  if (!(execute_length_m > 0.0)) throw std::invalid_argument("execute_length_m: must be > 0");
  if (!(sample_half_extent_m >= max_edge_m))
    throw std::invalid_argument("sample_half_extent_m: must be >= max_edge_m");
}

NbvpPlanner::NbvpPlanner(const Config& config, const Pose2_5& start)
    : config_(config),
      map_((config.validate(), perception::OccupancyMap::for_start(config.map, start.position_W.z()))),
      trav_(map_, config.traversability),
      refusals_(config.refusal_memory_s),
      gain_(map_, config.gain),
      rng_(config.seed) {}

void NbvpPlanner::add_scan(const Scan& scan) {
  // As the TARE planner: the robot knows the ground under its footprint.
  map_.insert_from_vehicle(scan, config_.gain.sensor_height_m, config_.traversability.footprint_radius_m,
                           config_.traversability.body_height_m);
  trav_.note_last_insert();
  const Eigen::Vector3d reach = Eigen::Vector3d::Constant(config_.map.max_range_m);
  scanned_W_.extend(scan.origin_W - reach);
  scanned_W_.extend(scan.origin_W + reach);
}

Eigen::AlignedBox3d NbvpPlanner::sample_box(const Eigen::Vector3d& robot_W) const {
  Eigen::AlignedBox3d box = config_.map.bounds_W.intersection(scanned_W_);
  if (std::isfinite(config_.sample_half_extent_m)) {
    const Eigen::Vector3d h = Eigen::Vector3d::Constant(config_.sample_half_extent_m);
    box = box.intersection(Eigen::AlignedBox3d(robot_W - h, robot_W + h));
  }
  return box;
}

double NbvpPlanner::node_gain(size_t cell) {
  const auto it = gain_cache_.find(cell);
  if (it != gain_cache_.end()) return it->second;
  const double g = gain_.unknown_volume_m3(gain_.eye_W(trav_.base_W(cell)));
  gain_cache_.emplace(cell, g);
  return g;
}

void NbvpPlanner::add_node(size_t cell, int parent) {
  NbvpNode n;
  n.cell = cell;
  n.base_W = trav_.base_W(cell);
  n.parent = parent;
  if (parent >= 0) {
    const NbvpNode& p = tree_[parent];
    n.cost_m = p.cost_m + (n.base_W - p.base_W).norm();
    n.gain_m3 = node_gain(cell);
    n.value = p.value + n.gain_m3 * std::exp(-config_.degressive_coeff_per_m * n.cost_m);
    max_gain_m3_ = std::max(max_gain_m3_, n.gain_m3);
  }
  tree_.push_back(n);
}

int NbvpPlanner::nearest(const Eigen::Vector3d& p_W) const {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(tree_.size()); ++i) {
    const double d = (tree_[i].base_W - p_W).squaredNorm();
    if (d < best_d) best_d = d, best = i;  // ties: the older node
  }
  return best;
}

void NbvpPlanner::seed_from_kept_branch() {
  // The paper keeps the rest of the best branch for the next tree. The map
  // has changed since: each kept node must still be drivable from the one
  // before it (the first from the robot), and its gain is recomputed.
  for (size_t cell : kept_) {
    if (cell == tree_.back().cell) continue;  // the robot stopped on it
    if (!trav_.is_traversable(cell)) break;
    const Eigen::Vector3d& from = tree_.back().base_W;
    if (!edge_traversable(trav_, from, trav_.base_W(cell))) break;
    add_node(cell, static_cast<int>(tree_.size()) - 1);
  }
  kept_.clear();
}

bool NbvpPlanner::extend(const Eigen::AlignedBox3d& box) {
  const auto sample = sampling::GroundSampler(trav_).sample(rng_, box);
  if (!sample) return false;
  const Eigen::Vector3d target = trav_.base_W(*sample);
  const int from = nearest(target);
  const auto cell = steer(trav_, tree_[from].base_W, target, config_.max_edge_m);
  if (!cell) return false;
  add_node(*cell, from);
  return true;
}

int NbvpPlanner::best_node() const {
  int best = -1;
  for (int i = 1; i < static_cast<int>(tree_.size()); ++i)
    if (best < 0 || tree_[i].value > tree_[best].value) best = i;  // ties: the older node
  return best;
}

void NbvpPlanner::grow_tree(size_t root_cell) {
  tree_.clear();
  gain_cache_.clear();
  max_gain_m3_ = 0.0;
  add_node(root_cell, -1);
  seed_from_kept_branch();
  const Eigen::AlignedBox3d box = sample_box(tree_.front().base_W);
  // The authors' loop: at least initial_nodes nodes, and on until a branch
  // has gain; give up past cutoff_nodes, or after too many failed extensions.
  int failures = 0;
  for (;;) {
    const int added = static_cast<int>(tree_.size()) - 1;
    if (gain_found() && added >= config_.initial_nodes) break;
    if (added >= config_.cutoff_nodes) break;
    if (failures > config_.max_failures_per_node * (added + 1)) break;
    if (!extend(box)) ++failures;
  }
}

Path NbvpPlanner::execute(int best) {
  best_branch_.clear();
  for (int i = best; i >= 0; i = tree_[i].parent) best_branch_.insert(best_branch_.begin(), i);
  std::vector<Eigen::Vector3d> points;
  for (int i : best_branch_) points.push_back(tree_[i].base_W);
  const sampling::PolylinePrefix prefix = polyline_prefix(points, config_.execute_length_m);
  kept_.clear();
  for (size_t k = prefix.next; k < best_branch_.size(); ++k)
    kept_.push_back(tree_[best_branch_[k]].cell);
  return drive_path(trav_, prefix.points_W);
}

PlanResult NbvpPlanner::plan(const Pose2_5& robot, double t_s) {
  const auto t_start = Clock::now();
  PlanResult result;
  trav_.refresh();
  refusals_.update(
      perception::refused_places(navigation().refusals_W, navigation().goal_unreachable, sent_, robot.position_W), t_s,
      trav_);
  best_branch_.clear();
  const auto root = trav_.floor_near(robot.position_W + Eigen::Vector3d(0, 0, 0.2), 1.0, 1.0);
  if (!root) {
    tree_.clear();
    result.mode = "no_floor";  // the footprint marks the floor with the next scan
    result.set("total_ms", ms_since(t_start), 3);
    return result;
  }
  grow_tree(*root);
  result.set("candidates", static_cast<double>(tree_.size()));
  const int best = best_node();
  boxed_in_cycles_ = tree_.size() == 1 ? boxed_in_cycles_ + 1 : 0;
  idle_cycles_ = gain_found() ? 0 : idle_cycles_ + 1;
  if (gain_found()) {
    result.path = start_at_robot(trav_, robot.position_W, execute(best));
    sent_ = result.path;
    result.set("selected", static_cast<double>(best_branch_.size() - 1));
    result.set("tour_gain", tree_[best].value);
    result.set("target_weight", tree_[best].gain_m3);
    result.mode = "local";
  } else if (boxed_in_cycles_ >= config_.done_after_cycles) {
    result.status = PlanStatus::kStuck;  // no drivable edge leaves the robot's cell
    result.mode = "stuck";
  } else if (idle_cycles_ >= config_.done_after_cycles) {
    result.status = PlanStatus::kDone;
    result.mode = "done";
  } else {
    kept_.clear();
    result.mode = tree_.size() == 1 ? "boxed_in" : "no_gain";
  }
  result.set("total_ms", ms_since(t_start), 3);
  return result;
}

}  // namespace oto::planners::nbvp
