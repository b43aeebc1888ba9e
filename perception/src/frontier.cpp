#include "oto/perception/frontier.hpp"

#include <algorithm>
#include <cstdint>

#include "oto/core/cell_map.hpp"

namespace oto::perception {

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
  const int64_t nx = g.dims().x(), ny = g.dims().y();
  const int64_t x0 = std::max<int64_t>(0, lo.x()), x1 = std::min(hi.x(), nx - 1);
  std::vector<size_t> out;
  if (x0 > x1) return out;
  // A row pass first: an UNKNOWN cell with a FREE 4-neighbour (the rule's
  // first, necessary part; off-grid counts as unknown) is flagged with
  // straight-line byte comparisons the compiler vectorises; only flagged
  // cells get the whole rule. The result is the rule applied to every cell.
  constexpr uint8_t kUnknown = static_cast<uint8_t>(CellState::kUnknown);
  constexpr uint8_t kFree = static_cast<uint8_t>(CellState::kFree);
  const size_t width = static_cast<size_t>(x1 - x0 + 1);
  const std::vector<uint8_t> off_grid(width, kUnknown);
  std::vector<uint8_t> padded(width + 2), flag(width);  // padded[i + 1] = row[x0 + i]
  const uint8_t* states = map.states();
  for (int64_t z = std::max<int64_t>(0, lo.z()); z <= std::min(hi.z(), g.dims().z() - 1); ++z)
    for (int64_t y = std::max<int64_t>(0, lo.y()); y <= std::min(hi.y(), ny - 1); ++y) {
      const uint8_t* row = states + g.index_of_local(x0, y, z);
      const uint8_t* south = y > 0 ? row - nx : off_grid.data();
      const uint8_t* north = y + 1 < ny ? row + nx : off_grid.data();
      padded.front() = x0 > 0 ? row[-1] : kUnknown;
      padded.back() = x1 + 1 < nx ? row[width] : kUnknown;
      std::copy(row, row + width, padded.begin() + 1);
      const uint8_t* west = padded.data();      // west[i] = row[i - 1]
      const uint8_t* east = padded.data() + 2;  // east[i] = row[i + 1]
      uint8_t any = 0;
      for (size_t i = 0; i < width; ++i) {
        const uint8_t f = (row[i] == kUnknown) &
                          ((west[i] == kFree) | (east[i] == kFree) | (south[i] == kFree) | (north[i] == kFree));
        flag[i] = f;
        any |= f;
      }
      if (!any) continue;
      for (size_t i = 0; i < width; ++i) {
        const int64_t x = x0 + static_cast<int64_t>(i);
        if (flag[i] && is_frontier(map, x, y, z)) out.push_back(g.index_of_local(x, y, z));
      }
    }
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

}  // namespace oto::perception
