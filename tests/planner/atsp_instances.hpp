#pragma once
// Random ATSP instances shared by the ATSP tests and benchmark.

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "oto/atsp/atsp.hpp"

namespace oto::testing {
using atsp::AtspProblem;

// Integer in [lo, hi] with our own mapping (identical on every standard library).
inline int uniform_int(std::mt19937_64& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<uint64_t>(hi - lo + 1));
}

// ftv-like: rounded Euclidean distances on a 1000 x 1000 grid plus an
// independent asymmetric surcharge in [0, noise] per arc.
inline AtspProblem euclidean_asymmetric(int n, uint64_t seed, int noise = 200) {
  std::mt19937_64 rng(seed);
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = uniform_int(rng, 0, 1000), y[i] = uniform_int(rng, 0, 1000);
  AtspProblem p{n, std::vector<double>(static_cast<size_t>(n) * n, 0.0)};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) p.at(i, j) = std::round(std::hypot(x[i] - x[j], y[i] - y[j])) + uniform_int(rng, 0, noise);
  return p;
}

}  // namespace oto::testing
