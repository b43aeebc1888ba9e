#pragma once
// The steps of the hierarchical planner's cycle that a method may replace:
// how the window's frontiers are found, how viewpoints are refined, and how
// they are ranked for the local tour. TARE's own are here; OTO's are in
// planners/oto (oto::make_strategies).

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <vector>

#include "oto/core/pose.hpp"
#include "oto/perception/graph_search.hpp"
#include "oto/perception/occupancy_map.hpp"
#include "oto/planners/tare/cycle_report.hpp"
#include "oto/planners/tare/viewpoint_selection.hpp"
#include "oto/planners/tare/viewpoints.hpp"

namespace oto::planners::tare {

// Finds the frontier cells in a window of the map each cycle.
class FrontierDetector {
 public:
  virtual ~FrontierDetector() = default;
  // The map cells a scan changed (all of them, and those into or out of occupied).
  virtual void note_changes(const std::vector<size_t>& /*changed*/, const std::vector<size_t>& /*occupancy*/) {}
  // The window's frontier cells, sorted grid indices.
  virtual std::vector<size_t> detect(const perception::OccupancyMap& map, const Eigen::AlignedBox3d& window) = 0;
  // False for TARE's full detection; true where the set is kept up to date
  // from the changes (then a measured full detection is compared with it).
  virtual bool incremental() const { return false; }
};

// TARE: every cell of the window, every cycle.
class FullWindowFrontiers : public FrontierDetector {
 public:
  std::vector<size_t> detect(const perception::OccupancyMap& map, const Eigen::AlignedBox3d& window) override;
};

// Rewrites the local viewpoints before the tour is chosen. Returns how many
// were merged (the refined_clusters statistic).
class ViewpointRefiner {
 public:
  virtual ~ViewpointRefiner() = default;
  virtual size_t refine(LocalViewpoints& local, const perception::OccupancyMap& map,
                        const perception::DistanceField& robot_field, const ViewpointConfig& view,
                        double coverage_range_m) = 0;
};

// How the local tour values viewpoints this cycle.
struct Ranking {
  UtilityFn utility;                      // of a viewpoint, given its marginal gain
  std::function<double(int)> from_robot;  // the tour's first-leg cost; empty: the path distance
};

class ViewpointRanking {
 public:
  virtual ~ViewpointRanking() = default;
  struct Cycle {
    const LocalViewpoints& local;
    const Pose2_5& robot;
    double t_s;
    const perception::OccupancyMap& map;
  };
  // The ranking may keep what it needs of the cycle; report gets its figures.
  virtual Ranking rank(const Cycle& cycle, CycleReport& report) = 0;
};

// TARE: a viewpoint's value is the gain it adds (scaled for merged ones).
class GainRanking : public ViewpointRanking {
 public:
  Ranking rank(const Cycle& cycle, CycleReport& report) override;
};

struct Strategies {
  std::unique_ptr<FrontierDetector> frontiers = std::make_unique<FullWindowFrontiers>();
  std::unique_ptr<ViewpointRefiner> refiner;  // none: TARE
  std::unique_ptr<ViewpointRanking> ranking = std::make_unique<GainRanking>();
  bool for_oto_parts = false;  // built from ExplorationConfig::oto (planners::oto::make_strategies)
};

}  // namespace oto::planners::tare
