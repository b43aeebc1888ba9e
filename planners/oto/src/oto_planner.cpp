#include "oto/planners/oto/oto_planner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "oto/core/wall_clock.hpp"
#include "oto/planners/oto/frontier_tracker.hpp"

namespace oto::planners::oto {

namespace {

// The map's occupied surface points in the box (the enclosed-region cloud).
std::vector<Eigen::Vector3d> occupied_points_in(const perception::OccupancyMap& map, const Eigen::AlignedBox3d& box_W) {
  std::vector<Eigen::Vector3d> points;
  const auto lo = map.local_W(box_W.min()), hi = map.local_W(box_W.max());
  const auto& dims = map.grid().dims();
  for (int64_t z = std::max<int64_t>(lo.z(), 0); z <= std::min<int64_t>(hi.z(), dims.z() - 1); ++z)
    for (int64_t y = std::max<int64_t>(lo.y(), 0); y <= std::min<int64_t>(hi.y(), dims.y() - 1); ++y)
      for (int64_t x = std::max<int64_t>(lo.x(), 0); x <= std::min<int64_t>(hi.x(), dims.x() - 1); ++x) {
        const size_t i = map.grid().index_of_local(x, y, z);
        if (map.state(i) == perception::CellState::kOccupied) points.push_back(map.surface_W(i));
      }
  return points;
}

// §III-A: only the cells changed since the last cycle (and their neighbours)
// are re-checked; the window's frontiers are read off the tracker's set,
// which equals the full detector's (tested, and counted in runs that
// measure the full detector beside it).
class SelectiveFrontiers : public tare::FrontierDetector {
 public:
  void note_changes(const std::vector<size_t>& changed, const std::vector<size_t>& occupancy) override {
    changed_.insert(changed_.end(), changed.begin(), changed.end());
    occupancy_changed_.insert(occupancy_changed_.end(), occupancy.begin(), occupancy.end());
  }
  std::vector<size_t> detect(const perception::OccupancyMap& map, const Eigen::AlignedBox3d& window) override {
    tracker_.update(map, changed_, occupancy_changed_);
    changed_.clear();
    occupancy_changed_.clear();
    return tracker_.cells_in(window);
  }
  bool incremental() const override { return true; }

 private:
  FrontierTracker tracker_;
  std::vector<size_t> changed_;            // map changes the tracker has not seen
  std::vector<size_t> occupancy_changed_;  // ... of them, those into or out of occupied
};

// §III-C: Algorithm 2.
class Refinement : public tare::ViewpointRefiner {
 public:
  explicit Refinement(const RefinementConfig& config) : config_(config) {}
  size_t refine(tare::LocalViewpoints& local, const perception::OccupancyMap& map,
                const perception::DistanceField& robot_field, const tare::ViewpointConfig& view,
                double coverage_range_m) override {
    return refine_viewpoints(local, map, robot_field, config_, view, coverage_range_m).clusters;
  }

 private:
  RefinementConfig config_;
};

// §III-B: U = G exp(-(w_r c_r + w_l c_l + w_d c_d)), c_r from the enclosed
// boxes Algorithm 1 finds around the robot; the tour starts where U is best.
class UtilityRanking : public tare::ViewpointRanking {
 public:
  explicit UtilityRanking(const OtoConfig& config) : config_(config), detector_(config.enclosed) {}

  tare::Ranking rank(const Cycle& cycle, tare::CycleReport& report) override {
    costs_ = evaluate(cycle, report);
    const tare::LocalViewpoints& local = cycle.local;
    const EvaluationConfig& ev = config_.evaluation;
    tare::Ranking r;
    r.utility = [this, &local, &ev](int v, double marginal) {
      const double cost = costs_.empty() ? 0.0 : total_cost(ev, costs_[v]);
      return marginal * local.viewpoints[v].rank_scale * std::exp(-cost);
    };
    if (!costs_.empty())
      r.from_robot = [this, &local, &ev](int v) {
        return local.viewpoints[v].path_distance_m + first_leg_extra_m(ev, costs_[v]);
      };
    return r;
  }

 private:
  std::vector<EnclosedRegion> active_regions(const Cycle& cycle, tare::CycleReport& report);
  std::vector<ViewpointCosts> evaluate(const Cycle& cycle, tare::CycleReport& report);

  OtoConfig config_;
  EnclosedRegionDetector detector_;
  EnclosedRegionMemory regions_;
  std::optional<Eigen::Vector3d> last_detection_W_;
  double last_detection_s_ = 0.0;
  std::vector<ViewpointCosts> costs_;  // this cycle's, per local viewpoint
};

// Algorithm 1 around the robot when due, and the boxes that still hold work.
std::vector<EnclosedRegion> UtilityRanking::active_regions(const Cycle& cycle, tare::CycleReport& report) {
  const auto t0 = WallClock::now();
  const auto& ec = config_.enclosed;
  const Eigen::Vector3d& base = cycle.robot.position_W;
  const Eigen::Vector3d half(0.5 * ec.box_size_xy_m, 0.5 * ec.box_size_xy_m, 0.0);
  const Eigen::AlignedBox3d box(base - half, base + half + Eigen::Vector3d(0, 0, ec.box_height_m));
  const bool due = !last_detection_W_ || (base - *last_detection_W_).norm() >= config_.enclosed_redetect_m ||
                   cycle.t_s - last_detection_s_ >= config_.enclosed_redetect_s;
  if (due) {
    last_detection_W_ = base;
    last_detection_s_ = cycle.t_s;
    if (const auto region = detector_.detect(occupied_points_in(cycle.map, box), base)) {
      regions_.add(*region);
      report.enclosed = true;
    }
  }
  std::vector<Eigen::Vector3d> positions;
  for (const tare::Viewpoint& v : cycle.local.viewpoints) positions.push_back(v.base_W);
  std::vector<EnclosedRegion> active = regions_.update(positions, cycle.local.horizon_W);
  report.active_regions = active.size();
  report.times.enclosed_ms = ms_since(t0);
  return active;
}

std::vector<ViewpointCosts> UtilityRanking::evaluate(const Cycle& cycle, tare::CycleReport& report) {
  const EvaluationConfig& ev = config_.evaluation;
  const std::vector<EnclosedRegion> active = ev.enclosed_cost ? active_regions(cycle, report)
                                                              : std::vector<EnclosedRegion>{};
  std::vector<ViewpointCosts> costs(cycle.local.viewpoints.size());
  for (size_t i = 0; i < costs.size(); ++i) {
    const tare::Viewpoint& v = cycle.local.viewpoints[i];
    if (ev.enclosed_cost) costs[i].c_r = sub_region_cost(v.base_W, active);
    costs[i].c_l = v.path_distance_m;
    if (ev.direction_cost) costs[i].c_d = direction_cost(cycle.robot.position_W, cycle.robot.yaw_rad, v.base_W);
  }
  return costs;
}

}  // namespace

void OtoConfig::validate() const {
  if (!(enclosed_redetect_m >= 0.0)) throw std::invalid_argument("enclosed_redetect_m: must be >= 0");
  if (!(enclosed_redetect_s >= 0.0)) throw std::invalid_argument("enclosed_redetect_s: must be >= 0");
  evaluation.validate();
  enclosed.validate();
  try {
    refine.validate();
  } catch (const std::invalid_argument&) {  // the key a file sets
    throw std::invalid_argument("refinement_radius_m: must be > 0");
  }
}

tare::Strategies make_strategies(const OtoConfig& config) {
  config.validate();
  tare::Strategies s;
  if (config.selective_frontiers) s.frontiers = std::make_unique<SelectiveFrontiers>();
  if (config.refinement) s.refiner = std::make_unique<Refinement>(config.refine);
  if (config.evaluation.any()) s.ranking = std::make_unique<UtilityRanking>(config);
  s.for_oto_parts = true;
  return s;
}

std::unique_ptr<tare::ExplorationPlanner> make_planner(const tare::ExplorationConfig& config, const Pose2_5& start) {
  return std::make_unique<tare::ExplorationPlanner>(config, start, make_strategies(config.oto));
}

}  // namespace oto::planners::oto
