#pragma once
// The smallest useful exploration planner, and the example of adding one
// (docs/adding-a-planner.md): drive to the nearest reachable frontier
// cluster, plan again once there. It keeps its own occupancy map and
// traversability and uses nothing else of the other planners.

#include <vector>

#include "oto/perception/occupancy_map.hpp"
#include "oto/perception/traversability.hpp"
#include "oto/planners/planner.hpp"

namespace oto::planners::nearest_frontier {

class NearestFrontierPlanner : public Planner {
 public:
  struct Config {
    perception::OccupancyMap::Config map;
    perception::TraversabilityMap::Config traversability;
    double sensor_height_m = 0.75;
    double window_m = 60.0;        // frontiers are detected in this cube around the robot
    int min_cluster_cells = 8;     // smaller clusters are noise
    double goal_radius_m = 1.5;    // a cluster is driven to: the floor this close to its lowest cell
    double visited_radius_m = 1.0;  // goals this close to one already reached are not taken again
    // The keys of its `planner: nearest_frontier:` section (oto/sim/yaml_fields.hpp).
    static void fields(auto& v, auto& c) {
      v("window_m", c.window_m);
      v("min_cluster_cells", c.min_cluster_cells);
      v("goal_radius_m", c.goal_radius_m);
      v("visited_radius_m", c.visited_radius_m);
    }
    // Throws std::invalid_argument("field: reason").
    void validate() const;
  };

  NearestFrontierPlanner(const Config& config, const Pose2_5& start);

  void add_scan(const Scan& scan) override;
  PlanResult plan(const Pose2_5& robot, double t_s) override;
  Replanning replanning() const override { return Replanning::kWhenGoalDone; }
  const perception::OccupancyMap* occupancy_map() const override { return &map_; }

 private:
  Config config_;
  perception::OccupancyMap map_;
  perception::TraversabilityMap trav_;
  std::vector<Eigen::Vector3d> visited_goals_W_;
};

}  // namespace oto::planners::nearest_frontier
