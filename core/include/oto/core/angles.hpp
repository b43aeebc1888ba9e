#pragma once
// Angles in the plane.

#include <numbers>

namespace oto {

// a wrapped to [-pi, pi] by whole turns.
inline double wrap_angle(double a) {
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a < -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

}  // namespace oto
