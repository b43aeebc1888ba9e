#include "bench_check.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

#include "bench_common.hpp"
#include "bench_json.hpp"
#include "bench_layout.hpp"
#include "oto/json/writer.hpp"

namespace oto::bench {

namespace {

struct Expected {
  TrialKey key;
  double exploration_time_s = 0.0;
  double distance_m = 0.0;
};

std::vector<Expected> read_baseline(const fs::path& file) {
  const Json j = read_json_file(file);
  const Json* trials = find(j, "trials");
  if (!trials || !trials->is_array())
    throw InputError(file.string() + ": key 'trials' missing or not a list");
  std::vector<Expected> out;
  for (size_t i = 0; i < trials->size(); ++i) {
    const Json& t = (*trials)[i];
    const auto bad = [&](const char* key) {
      return InputError(file.string() + ": trials[" + std::to_string(i) + "]: key '" + key +
                        "' missing or of the wrong type");
    };
    const Json* world = find(t, "world");
    const Json* method = find(t, "method");
    const Json* seed = find(t, "seed");
    const Json* time = find(t, "exploration_time_s");
    const Json* distance = find(t, "distance_m");
    if (!world || !world->is_string()) throw bad("world");
    if (!method || !method->is_string()) throw bad("method");
    if (!seed || !seed->is_number_unsigned()) throw bad("seed");
    if (!time || !time->is_number()) throw bad("exploration_time_s");
    if (!distance || !distance->is_number()) throw bad("distance_m");
    out.push_back({{world->get<std::string>(), method->get<std::string>(), seed->get<uint64_t>()},
                   time->get<double>(),
                   distance->get<double>()});
  }
  return out;
}

std::string worse(const char* what, double now, double base, const char* unit) {
  return std::string(what) + " " + fixed(now, 1) + " " + unit + " is " +
         fixed(100.0 * (now / base - 1.0), 1) + " % above the baseline's " + fixed(base, 1) + " " +
         unit;
}

}  // namespace

std::string baseline_json(const fs::path& out) {
  json::Array trials;
  for (const TrialKey& key : find_finished(out)) {
    const TrialSummary s = read_summary(out, key);
    json::Object t;
    t.add("world", s.key.world)
        .add("method", s.key.method)
        .add("seed", s.key.seed)
        .add("status", s.status)
        .add("coverage", s.coverage, 6)
        .add("collisions", s.collisions)
        .add("exploration_time_s", s.exploration_time_s, 3)
        .add("distance_m", s.distance_m, 3);
    trials.push(t);
  }
  return json::Object().add("trials", trials).str() + "\n";
}

int check_bench(const fs::path& out, const fs::path& baseline, const CheckLimits& limits) {
  const std::vector<Expected> expected = read_baseline(baseline);
  std::vector<std::string> violations;
  const auto keys = find_finished(out);
  // Every finished trial meets the absolute limits; those in the baseline also its times and
  // distances.
  for (const auto& k : keys) {
    const TrialSummary s = read_summary(out, k);
    const std::string name = trial_name(k);
    if (s.status != "complete")
      violations.push_back(name + ": status " + s.status + " (want complete)");
    if (s.coverage < limits.min_coverage)
      violations.push_back(name + ": coverage " + fixed(s.coverage, 4) + " < " +
                           fixed(limits.min_coverage, 2));
    if (s.collisions > 0)
      violations.push_back(name + ": " + std::to_string(s.collisions) + " collisions");
    const auto base = std::find_if(expected.begin(), expected.end(),
                                   [&](const Expected& e) { return e.key == k; });
    if (base == expected.end()) continue;
    if (s.distance_m > base->distance_m * (1.0 + limits.tolerance))
      violations.push_back(name + ": " + worse("distance", s.distance_m, base->distance_m, "m"));
    if (s.exploration_time_s > base->exploration_time_s * (1.0 + limits.tolerance))
      violations.push_back(name + ": " +
                           worse("time", s.exploration_time_s, base->exploration_time_s, "s"));
  }
  for (const auto& e : expected)
    if (std::find(keys.begin(), keys.end(), e.key) == keys.end())
      violations.push_back(trial_name(e.key) + ": in the baseline but not finished in " +
                           out.string());
  if (keys.empty()) violations.push_back(out.string() + ": no finished trials");
  for (const auto& v : violations) std::printf("%s\n", v.c_str());
  if (violations.empty())
    std::printf("oto_bench check: %zu trials meet the limits and the baseline (%zu trials)\n",
                keys.size(), expected.size());
  return violations.empty() ? 0 : 1;
}

}  // namespace oto::bench
