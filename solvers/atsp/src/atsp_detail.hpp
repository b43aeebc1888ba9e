#pragma once
// Internals shared by atsp.cpp, atsp_exact.cpp and atsp_local_search.cpp.

#include <cstdint>
#include <vector>

#include "oto/atsp/atsp.hpp"

namespace oto::atsp::detail {

// Optimal closed tour by Held–Karp DP; order starts at node 0. O(2^n n^2).
std::vector<int> held_karp_tour(const AtspProblem& p);

struct IlsParams {
  int kicks = 0;
  double time_budget_ms = 0;
  uint64_t seed = 0;
  int neighbor_list_size = 0;
};

struct IlsResult {
  std::vector<int> order;  // closed tour, any rotation
  int kicks = 0;
  bool time_budget_hit = false;
};

// Iterated local search on a closed tour; needs p.n >= 4.
IlsResult iterated_local_search(const AtspProblem& p, const IlsParams& params);

}  // namespace oto::atsp::detail
