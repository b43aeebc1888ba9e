#include "oto/planners/tare/strategies.hpp"

#include "oto/perception/frontier.hpp"

namespace oto::planners::tare {

std::vector<size_t> FullWindowFrontiers::detect(const perception::OccupancyMap& map,
                                                const Eigen::AlignedBox3d& window) {
  return perception::FullFrontierDetector().detect(map, window);
}

Ranking GainRanking::rank(const Cycle& cycle, CycleReport&) {
  const LocalViewpoints& local = cycle.local;
  Ranking r;
  r.utility = [&local](int v, double marginal) { return marginal * local.viewpoints[v].rank_scale; };
  return r;
}

}  // namespace oto::planners::tare
