#include "oto/sim/regions.hpp"

#include <stdexcept>

namespace oto::sim {

std::vector<RegionResult> region_results(const std::vector<WorldRegion>& regions, const GroundTruth& gt,
                                         const std::vector<uint8_t>& observed,
                                         const std::vector<TrajectorySample>& trajectory) {
  if (observed.size() != gt.grid.size()) throw std::invalid_argument("region_results: observed size != grid size");
  std::vector<RegionResult> out;
  for (const WorldRegion& region : regions) {
    RegionResult r;
    r.name = region.name;
    for (const auto& s : trajectory)
      if (region.box_W.contains(s.position_W)) {
        r.visited = true;
        break;
      }
    size_t seen = 0;
    for (size_t i = 0; i < gt.grid.size(); ++i) {
      if (!gt.observable[i] || !region.box_W.contains(gt.grid.center(i))) continue;
      ++r.observable;
      seen += observed[i] != 0;
    }
    r.coverage = r.observable ? static_cast<double>(seen) / static_cast<double>(r.observable) : 1.0;
    out.push_back(r);
  }
  return out;
}

}  // namespace oto::sim
