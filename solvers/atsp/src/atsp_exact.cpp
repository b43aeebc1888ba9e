// Held–Karp: dp[S][j] = cheapest path from node 0 through exactly the nodes of
// S (a subset of 1..n-1), ending at j in S. Subsets are processed in increasing
// numeric order, so every subset is final before it is extended ("push" form).

#include <cstdint>
#include <limits>
#include <vector>

#include "atsp_detail.hpp"

namespace oto::atsp::detail {

std::vector<int> held_karp_tour(const AtspProblem& p) {
  const int n = p.n;
  if (n == 1) return {0};
  const int m = n - 1;  // node v >= 1 is bit v-1
  const size_t subsets = size_t{1} << m;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dp(subsets * m, kInf);
  std::vector<int8_t> parent(subsets * m, -1);  // previous node's bit; -1: came from node 0

  for (int j = 0; j < m; ++j) dp[(size_t{1} << j) * m + j] = p.at(0, j + 1);
  for (size_t s = 1; s < subsets; ++s) {
    for (int j = 0; j < m; ++j) {
      const double here = dp[s * m + j];
      if (!(s >> j & 1) || here == kInf) continue;
      for (int k = 0; k < m; ++k) {
        if (s >> k & 1) continue;
        const size_t idx = (s | size_t{1} << k) * m + k;
        const double cand = here + p.at(j + 1, k + 1);
        if (cand < dp[idx]) {  // strict: ties keep the first found, deterministically
          dp[idx] = cand;
          parent[idx] = static_cast<int8_t>(j);
        }
      }
    }
  }

  const size_t all = subsets - 1;
  int last = 0;
  double best = kInf;
  for (int j = 0; j < m; ++j) {
    const double c = dp[all * m + j] + p.at(j + 1, 0);
    if (c < best) best = c, last = j;
  }
  std::vector<int> order(n);
  order[0] = 0;
  size_t s = all;
  for (int pos = n - 1, j = last; pos >= 1; --pos) {
    order[pos] = j + 1;
    const int prev = parent[s * m + j];
    s &= ~(size_t{1} << j);
    j = prev;
  }
  return order;
}

}  // namespace oto::atsp::detail
