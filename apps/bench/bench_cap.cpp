#include "bench_cap.hpp"

#include <algorithm>
#include <cmath>

#include "bench_common.hpp"

namespace oto::bench {

std::optional<WorldCap> find_cap(const std::vector<fs::path>& dirs, const std::string& world,
                                 const std::vector<uint64_t>& seeds, double factor) {
  if (seeds.empty()) return {};
  WorldCap cap;
  bool first = true;
  for (const uint64_t seed : seeds) {
    const TrialKey key{world, kCapMethod, seed};
    const auto dir = std::find_if(dirs.begin(), dirs.end(),
                                  [&](const fs::path& d) { return is_finished(d, key); });
    if (dir == dirs.end()) return {};
    const TrialSummary s = read_summary(*dir, key);
    if (first || s.exploration_time_s > cap.max_oto_time_s) {
      cap.max_oto_time_s = s.exploration_time_s;
      cap.max_seed = seed;
      first = false;
    }
  }
  cap.cap_s = std::max(1.0, std::round(factor * cap.max_oto_time_s * 1000.0) / 1000.0);
  return cap;
}

bool within_cap(const TrialSummary& trial, double cap_s) {
  if (trial.status == "time_cap")
    return trial.sim_time_s >= cap_s - 1e-6 && trial.sim_time_s < cap_s + 0.5;
  return trial.sim_time_s < cap_s;
}

fs::path cap_file(const fs::path& out, const std::string& world) {
  return out / world / "cap.yaml";
}

void write_cap_file(const fs::path& out, const std::string& world, const WorldCap& cap,
                    double factor) {
  std::error_code ec;
  fs::create_directories(out / world, ec);
  const std::string text = "# oto_bench: methods other than " + std::string(kCapMethod) + " on " +
                           world + " stop at " + fixed(factor, 3) + " x the longest " + kCapMethod +
                           " exploration time (" + fixed(cap.max_oto_time_s, 3) + " s, seed " +
                           std::to_string(cap.max_seed) +
                           ")\nsim:\n  time_cap_s: " + fixed(cap.cap_s, 3) + "\n";
  write_text_atomic(cap_file(out, world), text);
}

}  // namespace oto::bench
