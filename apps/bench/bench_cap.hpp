#pragma once
// The paper's time cap (§IV-A: a run ends "when the time elapsed exceeds twice
// the duration of our method"): on each world, every method other than oto is
// capped at cap_factor x the longest oto exploration time on that world. The
// cap reaches oto_explore as DIR/<world>/cap.yaml (`sim: time_cap_s: X`).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench_layout.hpp"

namespace oto::bench {

struct WorldCap {
  double cap_s = 0.0;           // rounded to the millisecond, at least 1 s
  double max_oto_time_s = 0.0;  // the longest oto exploration time
  uint64_t max_seed = 0;        // the oto trial that set it
};

// The cap of `world` if every oto trial with one of `seeds` is finished in one
// of `dirs` (searched in order); nullopt otherwise (or if seeds is empty).
std::optional<WorldCap> find_cap(const std::vector<fs::path>& dirs, const std::string& world,
                                 const std::vector<uint64_t>& seeds, double factor);

// Whether a finished trial is what a run capped at cap_s gives: it ended
// before cap_s (a run ending earlier does not depend on the cap), or it hit
// the cap at cap_s (within half a second: a run stops at the first vehicle
// step at or past the cap). A trial that ran past cap_s, or was capped
// earlier, has to be run again.
bool within_cap(const TrialSummary& trial, double cap_s);

fs::path cap_file(const fs::path& out, const std::string& world);
void write_cap_file(const fs::path& out, const std::string& world, const WorldCap& cap,
                    double factor);

}  // namespace oto::bench
