#pragma once
// Known-map oracle: the route a planner that knew the TRUE mesh would drive.
// Viewpoints are the ground truth's own view poses; a greedy set cover picks
// enough of them to see the target share of the observable surface, the
// project's ATSP solver orders them from the start on shortest ground paths,
// and the legs are joined (and straightened where safe) into one route. The
// simulator then drives and judges that route like any other method's: the
// numbers here are the oracle's own estimates, never the run's metrics.
//
// Simulator side (it reads the true mesh); the planner library is used for
// its ATSP solver only.

#include <cstdint>
#include <string>
#include <vector>

#include "oto/atsp/atsp.hpp"
#include "oto/core/pose.hpp"
#include "oto/sim/reachable_ground.hpp"
#include "oto/sim/scenario.hpp"

namespace oto::sim {

// Greedy set cover with lazy gain updates: repeatedly takes the set covering
// the most still-uncovered elements (ties: the lowest index), until `target`
// elements are covered or no set adds any. Each set must hold strictly
// increasing elements below `universe` (std::invalid_argument otherwise).
struct SetCoverResult {
  std::vector<int> chosen;  // set indices in the order taken
  size_t covered = 0;       // elements covered by them
};
SetCoverResult greedy_set_cover(const std::vector<std::vector<uint32_t>>& sets, uint32_t universe,
                                size_t target);

struct OracleResult {
  Path route;                        // start, ..., last viewpoint: for sim::RouteDriver
  std::vector<int> route_nodes;      // ground-graph node of each route waypoint
  std::vector<int> tour_nodes;       // start node, then the viewpoints' nodes in visiting order
  std::vector<ViewPose> viewpoints;  // chosen view poses, in visiting order
  size_t candidates = 0;  // the ground truth's view poses the vehicle can drive to and stand on
  size_t observable_voxels = 0;
  size_t covered_voxels = 0;          // seen by the chosen viewpoints' noise-free scans
  double covered_fraction = 0.0;      // the oracle's estimate, not the simulator's coverage
  size_t greedy_viewpoints = 0;  // viewpoints the full cover (to coverage_target) took
  // The route replayed with noise-free scans every replay_spacing_m: the
  // share of the observable voxels they see (the oracle's estimate, used to
  // choose how many viewpoints to keep; the run's coverage is the simulator's).
  double replay_coverage = 0.0;
  double replay_worst_region_coverage = 1.0;  // the lowest region's share (1 with no regions)
  std::string replay_worst_region;            // its name ("" with no regions)
  int calibration_routes = 0;  // routes planned and replayed to choose the prefix
  double graph_length_m = 0.0;        // the legs' shortest ground paths, before straightening
  double tour_length_m = 0.0;         // geometric length of `route`
  size_t segments_touching_mesh = 0;  // route segments where the body touches the mesh (want 0)
  int atsp_kicks = 0;
  bool atsp_optimal = false;
  double atsp_wall_s = 0.0;     // wall clock of the ATSP solve: reporting only
  double compute_wall_s = 0.0;  // wall clock of the whole plan: reporting only
};

class KnownMapOracle {
 public:
  struct Config {
    // Share of the observable voxels the viewpoints must see. 0.95 is the
    // acceptance threshold every planner's run must reach (oto_bench check):
    // the oracle does the same job, so its tour is a reference for the
    // planners' distances, not for complete coverage.
    double coverage_target = 0.95;
    // A driving vehicle scans all along its route, not only at viewpoints,
    // so far fewer of them are needed than the cover of single scans says
    // (on mini 93 viewpoints, 186 m, where the planners drive 63-130 m). The
    // oracle keeps the shortest prefix of the greedy cover whose route,
    // replayed with noise-free scans every replay_spacing_m (2 m/s at the
    // 5 Hz scan rate), sees driven_coverage_target of the observable voxels
    // (bisection on the prefix length; 0 = off, keep the whole cover).
    double driven_coverage_target = 0.95;
    // ... and at least this share of every named region of the world (its
    // rooms, decks, ramps: WorldSpec::regions) with observable voxels. The
    // world-wide share alone lets the greedy order leave a region thin: on
    // the garage the route saw its top deck to 0.455 where every planner
    // covers every deck to >= 0.98. 0.80 is at the planners' own worst rooms
    // (0.79-0.87 on the indoor world), so the oracle is asked for no less
    // than they deliver, and not for more (0 = off).
    double driven_region_coverage_target = 0.80;
    double replay_spacing_m = 0.4;
    // Viewpoints only on nodes at least this far inside the reachable
    // ground (the start excepted). Boundary nodes stand 0.3-0.55 m from an
    // obstacle, so 0.25 m keeps the vehicle's centre >= 0.55 m from it, as
    // the planners keep theirs (>= 0.6 m). Without it the garage route went
    // into one-cell pockets between cars, and reversing out of them the
    // vehicle touched a car 4 times.
    double viewpoint_min_boundary_m = 0.25;
    // Edges near the edge of the reachable ground cost more, up to
    // wall_penalty_factor x their length on boundary nodes, falling linearly
    // to 1 at wall_penalty_range_m: routes keep to the middle of corridors,
    // so the 0.3 m vehicle does not shave walls. Reported lengths are
    // geometric, never penalised.
    double wall_penalty_range_m = 0.5;
    double wall_penalty_factor = 2.0;
    // A leg is straightened over nodes at least this far from the boundary,
    // walking the segment in steps of shortcut_sample_m.
    double shortcut_min_boundary_m = 0.25;
    double shortcut_sample_m = 0.05;
    // The ATSP local search's kick count decides the result; the time budget
    // is only a safety cap, hitting it is an error (the tour would depend on
    // the machine's speed). 60 s: the maze's 1134 nodes take 1.2 s with the
    // default kicks on a shared core, indoor's 646 nodes 0.5 s.
    int atsp_max_kicks = -1;  // -1: atsp::AtspSolver::default_kicks(n)
    double atsp_time_budget_ms = 60000.0;
    uint64_t atsp_seed = 1;
    int threads =
        2;  // for the viewpoint scans and the distance matrix; results do not depend on it
    void validate() const;  // throws ConfigValueError naming the key
  };

  explicit KnownMapOracle(const Config& config);

  // Needs the scenario's ground truth computed (Scenario::ground_truth). Throws
  // std::runtime_error if the ground graph or the scans disagree with it, or
  // if the ATSP time budget was hit.
  OracleResult plan(const Scenario& scenario) const;

  const Config& config() const { return config_; }

 private:
  Config config_;
};

}  // namespace oto::sim
