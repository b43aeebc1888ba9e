#pragma once
// Selective frontier updating (paper §III-A): the frontier set of the WHOLE
// map, kept up to date from the cells each insert reports as changed, instead
// of TARE's rescan of every cell of a window each cycle.
//
// Why this equals FullFrontierDetector over the whole map: is_frontier() reads
// only the cell's own 3 x 3 x 3 block (cells outside the grid read as unknown
// and never change). So a cell's status can change only when a cell of its
// block changes, and the cells whose block holds a changed cell c are exactly
// c's own block (the block relation is symmetric): for_each_dependent(c).
// Re-evaluating those after every change therefore keeps the set exact, and
// by induction from the empty map (which has no frontiers) it always is.
//
// Precondition: the tracker sees, in order, every changed-cell list of one
// map from its construction on (OccupancyMap::insert() includes the
// footprint cells marked since the previous insert). Duplicates, and cells
// that did not really change, are harmless: they only cost re-evaluations.
// The tracker remembers that map (it must outlive the tracker) and refuses
// another one, whose changes it has not seen.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "oto/perception/occupancy_map.hpp"

namespace oto::planners::oto {

class FrontierTracker {
 public:
  // Re-evaluates the dependents of the changed cells, each once. A cell's
  // frontier test reads whether it is unknown, whether its six face
  // neighbours are free, and whether any cell of its 3 x 3 x 3 block is
  // occupied. So a cell that went between unknown and free can only change
  // itself and its face neighbours; one that became or stopped being
  // occupied (listed in occupancy_changed as well) its whole block. Throws
  // std::invalid_argument if map is not the map of the previous updates.
  void update(const perception::OccupancyMap& map, const std::vector<size_t>& changed,
              const std::vector<size_t>& occupancy_changed);
  // The same with every change treated as an occupancy change (whole blocks).
  void update(const perception::OccupancyMap& map, const std::vector<size_t>& changed) {
    update(map, changed, changed);
  }

  // All frontier cells of the map: sorted grid indices.
  const std::vector<size_t>& cells() const { return cells_; }
  // The frontier cells that FullFrontierDetector::detect(map, window_W)
  // would return (same cell range rule), sorted. Empty before any update.
  std::vector<size_t> cells_in(const Eigen::AlignedBox3d& window_W) const;
  // Cells re-evaluated by the last update (the selective part's cost).
  size_t last_checked() const { return last_checked_; }

 private:
  // Per-cell bits: one byte per cell, like the map's own state vector.
  static constexpr uint8_t kFrontier = 1;  // in cells_
  static constexpr uint8_t kQueued = 2;    // already a candidate in this update

  void collect_candidates(const perception::OccupancyMap& map, const std::vector<size_t>& changed,
                          const std::vector<size_t>& occupancy_changed);
  void merge_changes();

  const perception::OccupancyMap* map_ = nullptr;
  std::vector<uint8_t> flags_;
  std::vector<size_t> cells_;
  std::vector<size_t> candidates_;  // reused between updates
  std::vector<size_t> added_, removed_;
  std::vector<size_t> merged_;
  size_t last_checked_ = 0;
};

}  // namespace oto::planners::oto
