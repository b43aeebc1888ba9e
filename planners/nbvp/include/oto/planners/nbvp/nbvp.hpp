#pragma once
// NBVP baseline: Bircher et al., "Receding Horizon 'Next-Best-View' Planner
// for 3D Exploration", ICRA 2016, on a ground vehicle.
//
// Every planning cycle an RRT is grown from the robot's floor cell over
// walkable ground (nodes are traversable floor cells of any deck or ramp,
// edges straight traversable drives of at most max_edge_m). A node's gain is
// the unknown volume its sensor would see (VolumetricGain); a branch is worth
// Σ gain(n)·exp(−λ·cost(n)) over its nodes, cost = path length from the
// root. Only the start of the best branch is driven (execute_length_m, the
// receding horizon); the rest seeds the next cycle's tree, re-checked and
// re-valued on the newer map. Exploration is done when no node of a tree
// grown to cutoff_nodes nodes sees more than zero_gain_m3, done_after_cycles
// cycles in a row. The LiDAR sees 360°, so unlike the paper's MAV camera
// nodes carry no yaw.

#include <Eigen/Geometry>
#include <limits>
#include <random>
#include <unordered_map>
#include <vector>

#include "oto/perception/occupancy_map.hpp"
#include "oto/perception/refusal_memory.hpp"
#include "oto/perception/traversability.hpp"
#include "oto/planners/planner.hpp"
#include "oto/planners/sampling/volumetric_gain.hpp"

namespace oto::planners::nbvp {

// A node of the exploration tree.
struct NbvpNode {
  size_t cell = 0;         // traversable floor cell
  Eigen::Vector3d base_W;  // vehicle base on it
  int parent = -1;         // index in the tree; -1 for the root
  double cost_m = 0.0;     // path length from the root along the tree
  double gain_m3 = 0.0;    // unknown volume seen from here (0 at the root)
  double value = 0.0;      // branch value: parent's + gain·exp(−λ·cost)
};

class NbvpPlanner : public Planner {
 public:
  struct Config {
    perception::OccupancyMap::Config map;
    perception::TraversabilityMap::Config traversability;
    double refusal_memory_s = 0.0;  // ours, from TARE's planner section (perception::RefusalMemory)
    // Sensor range, vertical FoV and height: the apps fill them from the
    // run's LiDAR as for the TARE planner (see VolumetricGain::Config).
    sampling::VolumetricGain::Config gain;
    // Defaults marked [nbvp] are the authors' released configuration
    // (github.com/ethz-asl/nbvplanner, interface_nbvp_rotors/resource/exploration.yaml).
    double max_edge_m = 1.0;              // [nbvp] nbvp/tree/extension_range
    double degressive_coeff_per_m = 0.5;  // [nbvp] nbvp/gain/degressive_coeff (λ)
    int initial_nodes = 30;               // [nbvp] nbvp/tree/initial_iterations
    int cutoff_nodes = 200;               // [nbvp] nbvp/tree/cuttoff_iterations
    // Failed extensions allowed per node before the cycle gives up (the
    // authors allow 1000; 100 bounds the work of a robot boxed in).
    int max_failures_per_node = 100;
    // [nbvp] uses 0 (nbvp/gain/zero) on the discounted branch value. With a
    // real LiDAR slivers of unknown space between beams stay visible from
    // somewhere forever, so gain is "found" when a node sees more than this
    // (about 37 cells of 0.3 m). It is tested on the node's own gain, not the
    // branch value: at λ = 0.5 a node 10 m away seeing 100 m³ is worth
    // 0.7 m³, and a threshold on values would end the exploration while
    // whole rooms were left (seen on the mini world).
    double zero_gain_m3 = 1.0;
    // The authors stop at the first cycle without gain; two more rule out
    // an unlucky tree at the cost of two idle seconds.
    int done_after_cycles = 3;
    // How much of the best branch is driven before the next cycle (the
    // paper and the release, exploration.cpp: its first edge, max_edge_m). A planning period at 2 m/s plus the braking
    // distance at 2.5 m/s² (0.8 m): the next plan arrives before the vehicle
    // slows down for the end of this one.
    double execute_length_m = 3.0;
    // Samples are drawn within this of the robot (infinity: the whole map,
    // as the paper samples its whole bounding box), and only where scans
    // have reached (the box of sensor ranges around the scan origins).
    double sample_half_extent_m = std::numeric_limits<double>::infinity();
    uint64_t seed = 1;
    // The keys a config file sets (see oto/sim/yaml_fields.hpp).
    static void fields(auto& v, auto& c) {
      v("max_edge_m", c.max_edge_m);
      v("degressive_coeff_per_m", c.degressive_coeff_per_m);
      v("initial_nodes", c.initial_nodes);
      v("cutoff_nodes", c.cutoff_nodes);
      v("max_failures_per_node", c.max_failures_per_node);
      v("zero_gain_m3", c.zero_gain_m3);
      v("done_after_cycles", c.done_after_cycles);
      v("execute_length_m", c.execute_length_m);
      v("sample_half_extent_m", c.sample_half_extent_m);
      v("gain_range_m", c.gain.range_m);
    }
    void validate() const;  // throws std::invalid_argument naming the field
  };

  NbvpPlanner(const Config& config, const Pose2_5& start);

  void add_scan(const Scan& scan) override;
  PlanResult plan(const Pose2_5& robot, double t_s) override;
  const perception::OccupancyMap& map() const { return map_; }
  const perception::OccupancyMap* occupancy_map() const override { return &map_; }

  const perception::TraversabilityMap& traversability() const { return trav_; }
  const sampling::VolumetricGain& gain() const { return gain_; }
  // The last cycle's tree (node 0 is the root) and its best branch (node
  // indices from the root to the best node; empty if nothing had gain).
  const std::vector<NbvpNode>& tree() const { return tree_; }
  const std::vector<int>& best_branch() const { return best_branch_; }

 private:
  // The tree from the robot's cell: the kept branch first, then samples.
  void grow_tree(size_t root_cell);
  void seed_from_kept_branch();
  bool extend(const Eigen::AlignedBox3d& sample_box);
  void add_node(size_t cell, int parent);
  int nearest(const Eigen::Vector3d& p_W) const;
  double node_gain(size_t cell);
  Eigen::AlignedBox3d sample_box(const Eigen::Vector3d& robot_W) const;
  int best_node() const;
  bool gain_found() const { return max_gain_m3_ > config_.zero_gain_m3; }
  // Drives the start of the best branch, keeps the rest.
  Path execute(int best);

  Config config_;
  perception::OccupancyMap map_;
  perception::TraversabilityMap trav_;
  perception::RefusalMemory refusals_;
  Path sent_;  // the last path sent (where navigation may give up)
  sampling::VolumetricGain gain_;
  std::mt19937_64 rng_;
  Eigen::AlignedBox3d scanned_W_;  // where scans have reached
  std::vector<NbvpNode> tree_;
  std::vector<int> best_branch_;
  std::vector<size_t> kept_;  // floor cells of the unexecuted rest of the last best branch
  std::unordered_map<size_t, double> gain_cache_;  // this cycle's gains by floor cell
  double max_gain_m3_ = 0.0;                       // the largest node gain of this cycle's tree
  int idle_cycles_ = 0;                            // consecutive cycles without gain
  int boxed_in_cycles_ = 0;  // consecutive cycles the tree could not leave the root
};

}  // namespace oto::planners::nbvp
