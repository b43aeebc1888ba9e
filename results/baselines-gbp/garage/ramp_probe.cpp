// GBP on a world to its end, then the map along a line (ramp_1 of the garage):
// floor found, traversable, gain at it, versus the frontier threshold.
#include <cstdio>
#include "oto/sim/scenario.hpp"
#include "planner_config.hpp"
#include "planner_driver.hpp"
#include "oto/planner/gbp.hpp"
using namespace oto;
int main(int argc, char** argv) {
  sim::Scenario scenario(argv[1], sim::RunConfig{});
  scenario.ground_truth({});
  const uint64_t seed = 1;
  auto gcfg = apps::load_gbp_config(scenario, {}, seed);
  auto owned = std::make_unique<planner::GbpPlanner>(gcfg, scenario.start());
  planner::GbpPlanner* gbp = owned.get();
  apps::PlannerDriver driver(std::move(owned));
  sim::SimConfig sc = scenario.config().sim;
  const sim::RunResult r = sim::run_simulation(scenario.sim_world(), scenario.config().vehicle, sc, driver, seed);
  std::printf("end t %.1f cov %.4f frontiers %zu\n", r.trajectory.back().t_s, r.coverage, gbp->frontiers().size());
  const double region = gbp->gain().region_volume_m3();
  std::printf("region %.1f m3, threshold (5%%) %.1f m3\n", region, 0.05 * region);
  const auto& m = gbp->map();
  const auto& trav = gbp->traversability();
  const double y = atof(argv[2]);
  for (double x = 50.0; x <= 92.0; x += 2.0) {
    const double zr = 3.5 + std::clamp((x - 56.3) / 32.0, 0.0, 1.0) * 3.5;  // the ramp's surface, roughly
    const Eigen::Vector3d p(x, y, zr + 0.3);
    const auto floor = trav.floor_near(Eigen::Vector3d(x, y, 8.0), 4.8, 0.0);
    const double fz = floor ? trav.base_W(*floor).z() : -1.0;
    int unk = 0, occ = 0, fr = 0;
    for (double z = zr - 0.3; z <= zr + 2.0; z += 0.3) {
      auto s = m.state(Eigen::Vector3d(x, y, z));
      unk += s == planner::CellState::kUnknown; occ += s == planner::CellState::kOccupied; fr += s == planner::CellState::kFree;
    }
    double g = -1;
    if (floor) g = gbp->gain().unknown_volume_m3(gbp->gain().eye_W(trav.base_W(*floor)));
    std::printf("x %.1f zr %.2f fz %.2f floor %d trav %d column unk %d occ %d free %d gain %.1f\n", x, zr, fz, (int)floor.has_value(),
                floor ? (int)trav.is_traversable(*floor) : -1, unk, occ, fr, g);
  }
}
