#pragma once
// CI regression mode. `baseline` writes, as JSON, the outcome of every
// finished trial of a bench (per world/method/seed: status, coverage,
// collisions, exploration_time_s, distance_m); `check` compares a finished
// bench with such a file and fails on coverage below min_coverage, any
// collision, any status other than complete, a baseline trial missing, or a
// distance or time more than `tolerance` above the baseline's.

#include <filesystem>
#include <string>

namespace oto::bench {

struct CheckLimits {
  double min_coverage = 0.95;
  double tolerance = 0.10;  // relative, on distance and time
};

std::string baseline_json(const std::filesystem::path& out);

// Prints one line per violation on stdout (or one line saying all is well);
// returns 0 if there is none, 1 otherwise. Throws InputError for a missing
// or malformed baseline.
int check_bench(const std::filesystem::path& out, const std::filesystem::path& baseline,
                const CheckLimits& limits);

}  // namespace oto::bench
