#pragma once
// Sight lines from candidate viewpoints to targets that were blocked in the
// last planning cycle, each with the occupied cell that blocked it. Such a
// line is still blocked while that cell stays occupied: the walk from the
// eye to the target visits the same cells in the same order, so it reaches
// the blocker again unless an earlier cell became occupied, and is blocked
// either way. One lookup and one cell state then replace a walk; in the
// garage ~93 % of the lines tested are blocked (the decks above and below)
// and ~80 % of those were blocked the cycle before. (OccupancyMap's hits are
// sticky, so a blocker never clears there; the check keeps the cache right
// for any map rule.)
//
// A line is named by its eye's floor cell and its target's cell: the eye is
// the floor cell's base plus a fixed sensor height and the target the target
// cell's centre, so one cache serves one map and one sensor height.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "oto/core/cell_map.hpp"

namespace oto::perception {

class BlockedSightCache {
 public:
  // The cell that blocked the line from eye_floor to target last cycle, if
  // the line was noted then.
  std::optional<size_t> blocker(size_t eye_floor, size_t target) const;
  // Notes this cycle's blocker of a line. Throws std::out_of_range for grid
  // indices of 2^32 and beyond (the map's grid is capped far below).
  void note(size_t eye_floor, size_t target, size_t blocker);
  // What this cycle noted becomes what the next one finds; the rest is dropped.
  void next_cycle();
  size_t size_last() const { return last_.size(); }

 private:
  CellMap<uint32_t> last_, now_;
};

}  // namespace oto::perception
