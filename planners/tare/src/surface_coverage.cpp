#include "oto/planners/tare/surface_coverage.hpp"

#include <map>
#include <stdexcept>

namespace oto::planners::tare {

void SurfaceCoverage::Config::validate() const {
  if (!(coverage_range_m > 0.0)) throw std::invalid_argument("coverage_range_m: must be > 0");
}

SurfaceCoverage::SurfaceCoverage(const perception::OccupancyMap& map, const Config& config)
    : map_(map), config_(config), covered_(map.grid().size(), 0), given_up_(map.grid().size(), 0) {
  config_.validate();
}

void SurfaceCoverage::update(const Scan& scan) {
  const double r2 = config_.coverage_range_m * config_.coverage_range_m;
  for (const auto& p : scan.points_W) {
    if ((p.cast<double>() - scan.origin_W).squaredNorm() > r2) continue;
    if (const auto idx = map_.index_W(p.cast<double>())) covered_[*idx] = 1;
  }
}

std::vector<TargetBlock> collect_targets(const perception::OccupancyMap& map, const SurfaceCoverage& coverage,
                                         const std::vector<size_t>& frontier_cells,
                                         const Eigen::AlignedBox3d& window_W, int block_cells) {
  const auto& g = map.grid();
  struct Acc {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::vector<size_t> cells;
  };
  // Ordered maps keep the output deterministic.
  std::map<std::tuple<int64_t, int64_t, int64_t, bool>, Acc> blocks;
  auto add = [&](size_t cell, bool frontier) {
    if (coverage.given_up(cell)) return;
    const auto l = g.local(cell);
    auto& a = blocks[{l.x() / block_cells, l.y() / block_cells, l.z() / block_cells, frontier}];
    a.sum += map.center_W(cell);
    a.cells.push_back(cell);
  };
  for (size_t f : frontier_cells)
    if (window_W.contains(map.center_W(f))) add(f, true);
  const auto lo = map.local_W(window_W.min()), hi = map.local_W(window_W.max());
  for (int64_t z = std::max<int64_t>(0, lo.z()); z <= std::min(hi.z(), g.dims().z() - 1); ++z)
    for (int64_t y = std::max<int64_t>(0, lo.y()); y <= std::min(hi.y(), g.dims().y() - 1); ++y)
      for (int64_t x = std::max<int64_t>(0, lo.x()); x <= std::min(hi.x(), g.dims().x() - 1); ++x) {
        const size_t i = g.index_of_local(x, y, z);
        if (map.state(i) == perception::CellState::kOccupied && !coverage.covered(i)) add(i, false);
      }
  std::vector<TargetBlock> out;
  out.reserve(blocks.size());
  for (const auto& [key, a] : blocks) {
    const Eigen::Vector3d centroid = a.sum / static_cast<double>(a.cells.size());
    size_t best = a.cells.front();
    double best_d = INFINITY;
    for (size_t c : a.cells) {
      const double d = (map.center_W(c) - centroid).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = c;
      }
    }
    out.push_back({best, map.center_W(best), static_cast<int>(a.cells.size()), std::get<3>(key), a.cells});
  }
  return out;
}

}  // namespace oto::planners::tare
