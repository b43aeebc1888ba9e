#pragma once
// Where a bench keeps its trials: DIR/<world>/<method>/seed-<k>/, each written
// by one oto_explore run (atomically: staged in seed-<k>.partial-PID/ and
// renamed). A trial is finished when its summary.json exists; anything else
// in its place (staging leftovers of a killed run) is stale.

#include <compare>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace oto::bench {

namespace fs = std::filesystem;

// The method whose exploration times set the other methods' time cap.
inline constexpr const char* kCapMethod = "oto";

struct TrialKey {
  std::string world;
  std::string method;  // the variant's folder name, e.g. "oto-ablation-no_refinement"
  uint64_t seed = 0;
  bool operator==(const TrialKey&) const = default;
};

// The one order of everything (trial indices for --shard, tables, plots):
// worlds in the paper's order (maze, indoor, garage) then by name, methods by
// name, seeds by number.
bool trial_less(const TrialKey& a, const TrialKey& b);
bool world_less(const std::string& a, const std::string& b);

std::string trial_name(const TrialKey& key);  // "maze/oto/seed-3"
fs::path trial_dir(const fs::path& out, const TrialKey& key);
bool is_finished(const fs::path& out, const TrialKey& key);

// Removes seed-<k>.partial-* (oto_explore's staging folders and the .old
// folders of an interrupted replace) of this trial, and its folder if that
// holds no summary.json (a trial of this bench that never finished). Only
// call it for trials no running process is writing.
void remove_staging(const fs::path& out, const TrialKey& key);

// What the report, the cap and the check read from a finished trial.
struct TrialSummary {
  TrialKey key;
  std::string status;
  double exploration_time_s = 0.0;
  double distance_m = 0.0;
  double coverage = 0.0;
  double explored_volume_m3 = 0.0;
  double sim_time_s = 0.0;
  int64_t collisions = 0;
  std::optional<double> planner_ms_median;          // planner methods only
  std::optional<double> frontier_update_ms_median;  // planner methods only
  // First time the simulator's coverage reached 0.90 / 0.95 (metrics.csv);
  // empty if it never did or the trial has no metrics.csv.
  std::optional<double> time_to_90_s, time_to_95_s;
};

// Reads DIR/<trial>/summary.json; throws InputError naming the file.
TrialSummary read_summary(const fs::path& out, const TrialKey& key);

// Every finished trial under out, in trial order.
std::vector<TrialKey> find_finished(const fs::path& out);

}  // namespace oto::bench
