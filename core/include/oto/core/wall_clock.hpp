#pragma once
// The wall clock, for a component's report of its own runtime only: no
// algorithm reads it to decide anything.

#include <chrono>

namespace oto {

using WallClock = std::chrono::steady_clock;

// Wall time since t0, in ms.
inline double ms_since(WallClock::time_point t0) {
  return std::chrono::duration<double, std::milli>(WallClock::now() - t0).count();
}

}  // namespace oto
