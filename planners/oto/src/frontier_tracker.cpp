#include "oto/planners/oto/frontier_tracker.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "oto/perception/frontier.hpp"

namespace oto::planners::oto {

void FrontierTracker::update(const perception::OccupancyMap& map, const std::vector<size_t>& changed,
                             const std::vector<size_t>& occupancy_changed) {
  if (map_ == nullptr) {
    map_ = &map;
    flags_.assign(map.grid().size(), 0);
  } else if (map_ != &map) {
    throw std::invalid_argument("FrontierTracker::update: a tracker follows one map only");
  }
  collect_candidates(map, changed, occupancy_changed);
  const auto& g = map.grid();
  added_.clear();
  removed_.clear();
  for (size_t i : candidates_) {
    flags_[i] &= static_cast<uint8_t>(~kQueued);
    const auto l = g.local(i);
    const bool now = is_frontier(map, l.x(), l.y(), l.z());
    if (now == ((flags_[i] & kFrontier) != 0)) continue;
    flags_[i] ^= kFrontier;
    (now ? added_ : removed_).push_back(i);
  }
  last_checked_ = candidates_.size();
  if (!added_.empty() || !removed_.empty()) merge_changes();
}

// The union of the changed cells' dependents, each cell once: the queued
// bit de-duplicates without sorting (neighbouring changed cells share most
// of them) and is cleared again as the candidates are evaluated.
void FrontierTracker::collect_candidates(const perception::OccupancyMap& map, const std::vector<size_t>& changed,
                                         const std::vector<size_t>& occupancy_changed) {
  candidates_.clear();
  const auto& g = map.grid();
  auto queue = [&](size_t i) {
    if (flags_[i] & kQueued) return;
    flags_[i] |= kQueued;
    candidates_.push_back(i);
  };
  for (size_t c : occupancy_changed) {
    const auto l = g.local(c);
    for_each_dependent(map, l.x(), l.y(), l.z(), queue);
  }
  static constexpr int kFaces[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (size_t c : changed) {
    queue(c);
    const auto l = g.local(c);
    for (const auto& d : kFaces)
      if (g.contains_local(l.x() + d[0], l.y() + d[1], l.z() + d[2]))
        queue(g.index_of_local(l.x() + d[0], l.y() + d[1], l.z() + d[2]));
  }
}

// cells_ = (cells_ \ removed_) u added_, in O(|cells_| + k log k) for k
// changes: a linear pass over a few thousand indices, far cheaper than a
// std::set (a node per cell, and a copy to a vector on every read anyway).
void FrontierTracker::merge_changes() {
  std::sort(added_.begin(), added_.end());
  std::sort(removed_.begin(), removed_.end());
  merged_.clear();
  std::set_difference(cells_.begin(), cells_.end(), removed_.begin(), removed_.end(), std::back_inserter(merged_));
  const auto middle = static_cast<std::ptrdiff_t>(merged_.size());
  merged_.insert(merged_.end(), added_.begin(), added_.end());
  std::inplace_merge(merged_.begin(), merged_.begin() + middle, merged_.end());
  cells_.swap(merged_);
}

std::vector<size_t> FrontierTracker::cells_in(const Eigen::AlignedBox3d& window_W) const {
  std::vector<size_t> out;
  if (map_ == nullptr) return out;
  const auto& g = map_->grid();
  // The detector's range: keys of the window's corners, clamped to the grid.
  using Key = Eigen::Matrix<int64_t, 3, 1>;
  const Key lo = map_->local_W(window_W.min()).cwiseMax(Key::Zero());
  const Key hi = map_->local_W(window_W.max()).cwiseMin(g.dims() - Key::Ones());
  if ((lo.array() > hi.array()).any()) return out;
  // Indices are z-major, so the window's layers are one contiguous run of cells_.
  const auto first = std::lower_bound(cells_.begin(), cells_.end(), g.index_of_local(0, 0, lo.z()));
  const auto last = std::lower_bound(first, cells_.end(), g.index_of_local(0, 0, hi.z() + 1));
  for (auto it = first; it != last; ++it) {
    const auto l = g.local(*it);
    if (l.x() >= lo.x() && l.x() <= hi.x() && l.y() >= lo.y() && l.y() <= hi.y()) out.push_back(*it);
  }
  return out;
}

}  // namespace oto::planners::oto
