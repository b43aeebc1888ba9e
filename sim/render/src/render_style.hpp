#pragma once
// Internal to the renderer: the palette of the images (see render_scene.cpp
// for the visual choices).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "render_internal.hpp"

namespace oto::sim::render_detail {

inline constexpr double kPi = 3.14159265358979323846;

struct Rgbf {
  float r, g, b;
};

template <size_t N>
inline Rgbf sample_table(const std::array<Rgbf, N>& table, float t) {
  t = std::clamp(t, 0.0f, 1.0f) * static_cast<float>(N - 1);
  const size_t i = std::min(static_cast<size_t>(t), N - 2);
  const float f = t - static_cast<float>(i);
  const Rgbf& a = table[i];
  const Rgbf& b = table[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

// matplotlib "plasma" at t = 0, 0.1, ..., 1.
inline constexpr std::array<Rgbf, 11> kPlasma = {{{0.050f, 0.030f, 0.528f},
                                                  {0.255f, 0.016f, 0.616f},
                                                  {0.416f, 0.000f, 0.659f},
                                                  {0.561f, 0.051f, 0.643f},
                                                  {0.694f, 0.165f, 0.565f},
                                                  {0.800f, 0.278f, 0.471f},
                                                  {0.882f, 0.392f, 0.384f},
                                                  {0.949f, 0.518f, 0.294f},
                                                  {0.988f, 0.651f, 0.212f},
                                                  {0.988f, 0.808f, 0.145f},
                                                  {0.941f, 0.976f, 0.129f}}};

// Height ramp for the world: slate blue floors to light grey wall tops.
inline constexpr std::array<Rgbf, 5> kHeight = {{{0.20f, 0.26f, 0.36f},
                                                 {0.27f, 0.36f, 0.48f},
                                                 {0.40f, 0.50f, 0.60f},
                                                 {0.62f, 0.68f, 0.74f},
                                                 {0.88f, 0.89f, 0.90f}}};

inline Rgbf time_colour(float t) { return sample_table(kPlasma, 0.15f + 0.85f * t); }

inline uint8_t to_byte(float v) {
  return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}
inline Rgba rgba(Rgbf c, float alpha = 1.0f, float scale = 1.0f) {
  return {to_byte(c.r * scale), to_byte(c.g * scale), to_byte(c.b * scale), to_byte(alpha)};
}
inline Rgbf mix(Rgbf a, Rgbf b, float f) {
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

inline constexpr Rgba kBackground{18, 20, 26, 255};
inline constexpr Rgbf kBackgroundF{18 / 255.0f, 20 / 255.0f, 26 / 255.0f};
inline constexpr Rgbf kStartColour{0.16f, 0.86f, 0.32f};
inline constexpr Rgbf kEndColour{0.93f, 0.16f, 0.16f};
inline constexpr Rgbf kPointColour{0.55f, 0.88f, 1.0f};
inline constexpr Rgba kOutline{8, 8, 12, 255};
inline constexpr Rgba kWhite{245, 245, 245, 255};

}  // namespace oto::sim::render_detail
