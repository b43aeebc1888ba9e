#pragma once
// TARE's global representation: the exploration bounds cut into subspaces
// (a grid of cells), each unseen, exploring or covered. Cells under the local
// horizon take their state from the local viewpoints; elsewhere frontier
// clusters mark unseen cells as exploring. Each exploring cell keeps a goal:
// a traversable floor cell from which it can be explored.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "oto/perception/frontier.hpp"
#include "oto/planners/tare/viewpoints.hpp"

namespace oto::planners::tare {

enum class SubspaceState : uint8_t { kUnseen, kExploring, kCovered };

class Subspaces {
 public:
  struct Config {
    double cell_size_m = 6.0;       // TARE: horizon / 5
    double cell_height_m = 10.0;    // one layer for single-level worlds; deck spacing for garages
    double min_gain = 15.0;         // a viewpoint at least this good keeps its cell exploring
    double reached_radius_m = 2.0;  // a goal this close to the robot is reached
    // The keys a config file sets (see oto/sim/yaml_fields.hpp).
    static void fields(auto& v, auto& c) {
      v("cell_size_m", c.cell_size_m);
      v("cell_height_m", c.cell_height_m);
      v("min_gain", c.min_gain);
      v("reached_radius_m", c.reached_radius_m);
    }
    void validate() const;
  };
  Subspaces(const Eigen::AlignedBox3d& bounds_W, const Config& config);

  // Cells whose centre lies in the inner part of the horizon are judged by the
  // local viewpoints: exploring if one of their viewpoints has gain, else covered.
  void update_from_local(const LocalViewpoints& local, double inner_margin_m);
  // `open_clusters` are the frontiers the robot has not yet looked at from
  // close by (the planner's rule). Clusters with a floor near their lowest
  // cell (a goal for a ground robot), counted in that cell's subspace, make an unseen cell
  // exploring, and a covered cell too once it holds more than reopen_margin_cells such cells: a
  // cell is covered only when its viewpoints are exhausted and its reachable frontiers were
  // visited, wherever the robot happened to pass.
  void update_from_frontiers(const std::vector<perception::FrontierCluster>& open_clusters,
                             const perception::TraversabilityMap& trav, size_t reopen_margin_cells);
  void mark_unreachable(size_t cell) { unreachable_[cell] = 1; }
  // The cell's goal, checked against the current map: scans after it was
  // set can refine its floor away (a ramp's cells), and a search to it then
  // fails at once although the ground round it is reachable. Such a goal
  // moves to the nearest floor within 1 m (kept if there is none).
  std::optional<size_t> refresh_goal(size_t cell, const perception::TraversabilityMap& trav);
  // The robot stood at the cell's goal (at robot_W) and its scans from there
  // resolved nothing more: covered until new evidence reopens it (the planner
  // also closes the cell's open frontiers). A goal within reached_radius_m
  // of where the robot gave up is not set again: it would send the robot to
  // where it already stands (the frontiers there are beyond what the ground
  // lets it see), and the cell would flip between covered and exploring
  // with the robot standing still. Records never expire: new frontiers
  // whose floor lies in such a ball do not reopen the cell with a goal
  // there (they can with a goal elsewhere in it).
  void accept_as_covered(size_t cell, const Eigen::Vector3d& robot_W);
  // True if the robot gave up on `cell` within reached_radius_m of p_W.
  bool given_up_near(size_t cell, const Eigen::Vector3d& p_W) const;

  size_t size() const { return state_.size(); }
  SubspaceState state(size_t cell) const { return state_[cell]; }
  bool unreachable(size_t cell) const { return unreachable_[cell] != 0; }
  std::optional<size_t> goal(size_t cell) const { return goal_[cell]; }
  Eigen::Vector3d centre_W(size_t cell) const;
  std::optional<size_t> cell_of(const Eigen::Vector3d& p_W) const;
  // Exploring cells with a goal that were not found unreachable.
  std::vector<size_t> exploring() const;
  // Exploring cells the robot found it cannot reach.
  size_t num_unreachable() const;

 private:
  Config config_;
  Eigen::AlignedBox3d bounds_W_;
  Eigen::Vector3i dims_;
  std::vector<SubspaceState> state_;
  std::vector<std::optional<size_t>> goal_;
  std::vector<double> goal_gain_;
  std::vector<uint8_t> unreachable_;
  std::vector<std::vector<Eigen::Vector3d>>
      given_up_at_W_;                             // per cell: where the robot accepted it
  static constexpr size_t kMinGroundCells = 200;  // 18 m² at 0.3 m: not the top of a box or a wall
};

}  // namespace oto::planners::tare
