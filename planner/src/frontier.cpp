#include "oto/planner/frontier.hpp"

#include <algorithm>
#include <cstdint>

#include "oto/planner/cell_map.hpp"

namespace oto::planner {

bool is_frontier(const OccupancyMap& map, int64_t x, int64_t y, int64_t z) {
  if (!map.grid().contains_local(x, y, z) || map.state_local(x, y, z) != CellState::kUnknown) return false;
  const bool free_beside = map.state_local(x + 1, y, z) == CellState::kFree ||
                           map.state_local(x - 1, y, z) == CellState::kFree ||
                           map.state_local(x, y + 1, z) == CellState::kFree ||
                           map.state_local(x, y - 1, z) == CellState::kFree;
  if (!free_beside || map.state_local(x, y, z + 1) == CellState::kFree ||
      map.state_local(x, y, z - 1) == CellState::kFree)
    return false;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (map.state_local(x + dx, y + dy, z + dz) == CellState::kOccupied) return false;
  return true;
}

std::vector<size_t> FullFrontierDetector::detect(const OccupancyMap& map,
                                                 const Eigen::AlignedBox3d& window_W) const {
  const auto& g = map.grid();
  const auto lo = map.local_W(window_W.min());
  const auto hi = map.local_W(window_W.max());
  std::vector<size_t> out;
  for (int64_t z = std::max<int64_t>(0, lo.z()); z <= std::min(hi.z(), g.dims().z() - 1); ++z)
    for (int64_t y = std::max<int64_t>(0, lo.y()); y <= std::min(hi.y(), g.dims().y() - 1); ++y)
      for (int64_t x = std::max<int64_t>(0, lo.x()); x <= std::min(hi.x(), g.dims().x() - 1); ++x)
        if (is_frontier(map, x, y, z)) out.push_back(g.index_of_local(x, y, z));
  return out;  // sorted: generated in index order
}

std::vector<FrontierCluster> cluster_frontiers(const OccupancyMap& map, const std::vector<size_t>& cells,
                                               size_t min_size) {
  const auto& g = map.grid();
  std::vector<size_t> sorted = cells;
  std::sort(sorted.begin(), sorted.end());
  // Cells not yet in a cluster: 1 = open. Flat open addressing, because
  // each cell probes its 26 neighbours and most probes miss.
  CellMap<uint8_t> open(sorted.size());
  for (size_t i : sorted) open.try_emplace(i).first = 1;
  const auto take = [&open](size_t i) {
    uint8_t* o = open.find(i);
    if (!o || !*o) return false;
    *o = 0;
    return true;
  };
  std::vector<FrontierCluster> clusters;
  for (size_t seed : sorted) {
    if (!take(seed)) continue;
    FrontierCluster c;
    c.cells.push_back(seed);  // breadth first: the cells are the queue
    for (size_t head = 0; head < c.cells.size(); ++head) {
      const auto l = g.local(c.cells[head]);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!g.contains_local(l.x() + dx, l.y() + dy, l.z() + dz)) continue;
            const size_t j = g.index_of_local(l.x() + dx, l.y() + dy, l.z() + dz);
            if (take(j)) c.cells.push_back(j);
          }
    }
    if (c.cells.size() < min_size) continue;
    std::sort(c.cells.begin(), c.cells.end());
    c.centroid_W.setZero();
    for (size_t i : c.cells) c.centroid_W += map.center_W(i);
    c.centroid_W /= static_cast<double>(c.cells.size());
    c.lowest_W = map.center_W(c.cells.front());  // indices are z-major
    clusters.push_back(std::move(c));
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const FrontierCluster& a, const FrontierCluster& b) { return a.cells.size() > b.cells.size(); });
  return clusters;
}

}  // namespace oto::planner
