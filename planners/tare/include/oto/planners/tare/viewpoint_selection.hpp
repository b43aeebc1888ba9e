#pragma once
// TARE's local selection: a randomized greedy set cover of the targets by the
// candidate viewpoints, repeated several times; each cover is ordered by the
// ATSP solver from the robot (optionally ending at an exit point toward the
// global goal), and the shortest tour is kept.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "oto/atsp/atsp.hpp"
#include "oto/planners/tare/viewpoints.hpp"

namespace oto::planners::tare {

struct SelectionConfig {
  int tries = 10;               // TARE: 10
  int random_pool = 3;          // later tries pick uniformly among the best few
  double min_gain = 15.0;       // stop covering when the best marginal gain (cells) falls below
  // TARE's release keeps last cycle's selected viewpoints in the new cover
  // while each alone still sees min_gain (SolveLocalCoverageProblem's
  // reused_viewpoint_indices); ours (false) covers afresh every cycle.
  bool reuse_last_selected = false;
  // The keys a config file sets (see oto/sim/yaml_fields.hpp).
  static void fields(auto& v, auto& c) {
    v("tries", c.tries);
    v("random_pool", c.random_pool);
    v("min_gain", c.min_gain);
    v("reuse_last_selected", c.reuse_last_selected);
  }
  void validate() const;
};

// Utility used to rank candidates: TARE ranks by raw gain; OTO re-weights it
// by its costs (viewpoint_evaluation.hpp). Arguments: the viewpoint's index
// in LocalViewpoints::viewpoints and its marginal gain.
using UtilityFn = std::function<double(int viewpoint, double marginal_gain)>;

struct LocalTour {
  std::vector<int> viewpoints;  // indices into LocalViewpoints::viewpoints, in visiting order
  double length_m = 0.0;        // robot -> ... (-> exit, or -> robot when closed)
  double covered_gain = 0.0;
  // Where the extra stop sits: before viewpoints[extra_before] (== size: after
  // the last); -1 without one.
  int extra_before = -1;
  // A loop with an exit and an entry: where the tour leaves the horizon and
  // comes back, before viewpoints[boundary_before]; exit_first says which of
  // the two comes first. -1 without them.
  int boundary_before = -1;
  bool exit_first = true;
};

// Costs of the ATSP over the chosen viewpoints (indices into the viewpoint list).
struct TourCosts {
  std::function<double(int, int)> between;  // path distance between two viewpoints
  std::function<double(int)> from_robot;    // first leg; empty: Viewpoint::path_distance_m
  Eigen::Vector3d robot_W = Eigen::Vector3d::Zero();
  // Where the tour leaves for the global goal (straight-line legs); none:
  // the tour ends anywhere, or loops back to the robot if closed.
  std::optional<Eigen::Vector3d> exit_W;
  // Closed tours only: where the global loop comes back into the horizon
  // (TARE's local path runs between the two, which a dummy node ties
  // together), so the tour is robot -> ... -> exit, entry -> ... -> robot.
  std::optional<Eigen::Vector3d> entry_W;
  // Without an exit (or with an entry): a loop back to the robot (TARE's
  // local tour) instead of an open tour whose return is free.
  bool closed = false;
  // An extra stop every tour passes right before or after the robot (TARE:
  // its previous lookahead point), priced in straight lines.
  std::optional<Eigen::Vector3d> extra_W;
};

// reused: viewpoints (indices into local.viewpoints) every cover starts
// with, whatever their marginal gain (TARE's reused viewpoints; the caller
// picks them).
std::optional<LocalTour> select_local_tour(const LocalViewpoints& local, const SelectionConfig& config,
                                           const UtilityFn& utility, const TourCosts& costs,
                                           const atsp::AtspSolver& solver, std::mt19937_64& rng,
                                           const std::vector<int>& reused = {});

// Last cycle's selected viewpoints that TARE's release selects again: those
// standing on one of last_floor_cells that alone still see min_gain.
std::vector<int> reusable_viewpoints(const LocalViewpoints& local, const std::vector<size_t>& last_floor_cells,
                                     double min_gain);

}  // namespace oto::planners::tare
