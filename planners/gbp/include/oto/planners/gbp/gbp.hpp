#pragma once
// GBP baseline: Dang et al., "Graph-based path planning for autonomous
// robotic exploration in subterranean environments", IROS 2019, on a ground
// vehicle.
//
// Local: a dense RRG in a box around the robot (vertices on walkable floor,
// straight traversable edges), shortest paths from the robot by Dijkstra,
// the volumetric gain of every vertex, and per path σ = (ν_0 = robot, ..., ν_m)
//   G(σ) = exp(−γ_S·S(σ, d_exp)) · Σ_{i≥1} gain(ν_i)·exp(−γ_D·D(ν_i)),
// D the path length to ν_i, S the distance between σ and a straight path of
// the same length along the exploration direction d_exp (dynamic time
// warping as in the paper, here over points 0.5 m apart and divided by their
// number, so S is in metres; d_exp: where the last path led, at first the
// start heading). The start of the best path (execute_length_m) is driven
// until replan_remaining_m before its end, then the next local plan is made.
// Global: a sparse graph of the robot's trajectory, the executed paths and
// the local paths to frontier vertices (vertices whose unknown share of the
// sensor region is above frontier_unknown_fraction). When no local path has
// gain the robot is routed along it to the frontier with the best
// gain·exp(−γ_D·distance); frontiers are re-valued on the current map then,
// and dropped once they have too little left. Done: no local gain and no
// frontier left.

#include <Eigen/Core>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "oto/perception/graph_search.hpp"
#include "oto/perception/occupancy_map.hpp"
#include "oto/perception/refusal_memory.hpp"
#include "oto/perception/traversability.hpp"
#include "oto/planners/gbp/ground_graph.hpp"
#include "oto/planners/planner.hpp"
#include "oto/planners/sampling/volumetric_gain.hpp"

namespace oto::planners::gbp {

class GbpPlanner : public Planner {
 public:
  struct Config {
    perception::OccupancyMap::Config map;
    perception::TraversabilityMap::Config traversability;
    double refusal_memory_s = 0.0;  // ours, from TARE's planner section (perception::RefusalMemory)
    // Sensor range, vertical FoV and height: filled from the run's LiDAR
    // (see VolumetricGain::Config; the authors count gain out to 20 m on
    // coarse 0.8 m voxels, we to 7.5 m on the map's cells, for speed).
    sampling::VolumetricGain::Config gain;
    // Defaults marked [gbp] are the authors' released ground-robot settings
    // (github.com/ntnu-arl/gbplanner_ros, gbplanner/config/smb/gbplanner_config.yaml).
    Eigen::Vector3d local_half_extent_m{15.0, 15.0, 3.0};  // [gbp] BoundedSpaceParams/Local
    double max_edge_m = 3.0;                               // [gbp] edge_length_max
    double neighbour_radius_m = 2.5;                       // [gbp] nearest_range (RRG connections)
    int max_vertices = 500;                                // [gbp] num_vertices_max
    int max_samples = 2000;                                // [gbp] num_loops_cutoff
    double length_penalty_per_m = 0.07;                    // [gbp] path_length_penalty (γ_D)
    double direction_penalty_per_m = 0.3;                  // [gbp] path_direction_penalty (γ_S)
    double execute_length_m = 6.0;                         // [gbp] traverse_length_max
    double frontier_unknown_fraction = 0.05;               // [gbp] frontier_percentage_threshold
    // Local exploration is over when the best path's gain is below this
    // (ours, as NBVP's zero_gain_m3).
    double zero_gain_m3 = 1.0;
    // Ours: frontier vertices kept this far apart (the global graph stays
    // sparse), at most this many new ones per local plan.
    double frontier_spacing_m = 3.0;
    int max_new_frontiers = 5;
    // Ours: a trajectory vertex joins the global graph every this much travel
    // (TARE's keypose spacing, roadmap.hpp).
    double trajectory_spacing_m = 1.5;
    // Ours: the next plan is made this far before the end of the current
    // path (the vehicle keeps moving), or when the robot left it. The
    // release (pci_general, planner_trigger_lead_time 0): once navigation
    // has finished the path, which 0 gives.
    double replan_remaining_m = 2.0;
    // Ours: unknown cells the gain model sees from where the robot stands
    // but its scans leave unknown this many cycles stop counting (see
    // VolumetricGain::note_view; the TARE planner's give-up rule for its
    // targets); 0: never.
    int give_up_views = 3;
    uint64_t seed = 1;
    // The keys a config file sets (see oto/sim/yaml_fields.hpp).
    static void fields(auto& v, auto& c) {
      v.xy("local_half_extent_xy_m", c.local_half_extent_m);  // x and y alike
      v("local_half_extent_z_m", c.local_half_extent_m.z());
      v("max_edge_m", c.max_edge_m);
      v("neighbour_radius_m", c.neighbour_radius_m);
      v("max_vertices", c.max_vertices);
      v("max_samples", c.max_samples);
      v("length_penalty_per_m", c.length_penalty_per_m);
      v("direction_penalty_per_m", c.direction_penalty_per_m);
      v("execute_length_m", c.execute_length_m);
      v("frontier_unknown_fraction", c.frontier_unknown_fraction);
      v("zero_gain_m3", c.zero_gain_m3);
      v("frontier_spacing_m", c.frontier_spacing_m);
      v("max_new_frontiers", c.max_new_frontiers);
      v("trajectory_spacing_m", c.trajectory_spacing_m);
      v("replan_remaining_m", c.replan_remaining_m);
      v("give_up_views", c.give_up_views);
      v("gain_range_m", c.gain.range_m);
    }
    void validate() const;  // throws std::invalid_argument naming the field
  };

  GbpPlanner(const Config& config, const Pose2_5& start);

  void add_scan(const Scan& scan) override;
  PlanResult plan(const Pose2_5& robot, double t_s) override;
  const perception::OccupancyMap& map() const { return map_; }
  const perception::OccupancyMap* occupancy_map() const override { return &map_; }

  const perception::TraversabilityMap& traversability() const { return trav_; }
  const sampling::VolumetricGain& gain() const { return gain_; }
  // The last local graph (vertex 0 is the robot), its shortest paths, the
  // volumetric gain of its vertices and the best path (vertices; empty if
  // none had gain).
  const GroundGraph& local_graph() const { return local_; }
  const GroundGraph::ShortestPaths& local_paths() const { return local_paths_; }
  const std::vector<double>& local_gains_m3() const { return local_gains_; }
  const std::vector<int>& best_local_path() const { return best_path_; }
  // Exploration gain of the path from the robot to local vertex v.
  double exploration_gain(int v) const;
  const GroundGraph& global_graph() const { return global_; }
  const std::vector<int>& frontiers() const { return frontiers_; }  // global vertices

 private:
  void build_local_graph(size_t root_cell);
  void evaluate_local_graph();
  double direction_distance_m(const std::vector<int>& path) const;
  std::optional<Path> local_step(PlanResult& result);
  std::optional<Path> global_step(int robot_vertex, PlanResult& result);
  // A grid route to a frontier the graph no longer connects (or dropping it).
  std::optional<Path> reconnect(int robot_vertex, PlanResult& result);
  // Global graph upkeep.
  int add_global(size_t cell, int previous);
  void add_trajectory_vertex(size_t cell);
  void add_frontiers();
  void refresh_frontiers();
  double gain_at(size_t cell);
  bool following(const Pose2_5& robot, double t_s) const;
  // The drive along a chain of graph vertices (floor positions), each leg
  // re-routed by the proximity-costed A* (GBP's path improvement for safety:
  // graph edges keep only the hard clearance).
  Path improved_path(const std::vector<Eigen::Vector3d>& points_W);
  void commit(Path path, double t_s, std::string mode);

  Config config_;
  perception::OccupancyMap map_;
  perception::TraversabilityMap trav_;
  perception::RefusalMemory refusals_;
  perception::PathSearch search_;
  sampling::VolumetricGain gain_;
  std::mt19937_64 rng_;
  double frontier_gain_m3_;
  GroundGraph local_;
  GroundGraph::ShortestPaths local_paths_;
  std::vector<double> local_gains_;
  std::vector<int> best_path_;
  GroundGraph global_;
  std::unordered_map<size_t, int> global_of_cell_;
  std::vector<int> frontiers_;
  int last_trajectory_ = -1;
  Eigen::Vector2d exploration_dir_;  // unit, in the plane
  Path current_;                     // being driven
  std::string current_mode_;
  double current_deadline_s_ = 0.0;
  std::unordered_map<size_t, double> gain_cache_;  // this cycle's gains by floor cell
};

}  // namespace oto::planners::gbp
