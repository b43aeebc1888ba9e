#include "bench_layout.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <tuple>

#include "bench_common.hpp"
#include "bench_json.hpp"
#include "oto/apps/provenance.hpp"

namespace oto::bench {

namespace {

int paper_rank(const std::string& world) {
  static const std::array<const char*, 3> kPaperOrder = {"maze", "indoor", "garage"};
  for (size_t i = 0; i < kPaperOrder.size(); ++i)
    if (world == kPaperOrder[i]) return static_cast<int>(i);
  return static_cast<int>(kPaperOrder.size());
}

std::optional<uint64_t> parse_seed_dir(const std::string& name) {
  const std::string prefix = "seed-";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return {};
  const std::string digits = name.substr(prefix.size());
  if (digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) return {};
  return std::stoull(digits);
}

std::vector<fs::path> subdirs(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.' || name.find(".partial-") != std::string::npos) continue;
    if (it->is_directory(ec)) out.push_back(it->path());
  }
  return out;
}

}  // namespace

bool world_less(const std::string& a, const std::string& b) {
  return std::make_tuple(paper_rank(a), a) < std::make_tuple(paper_rank(b), b);
}

bool trial_less(const TrialKey& a, const TrialKey& b) {
  if (a.world != b.world) return world_less(a.world, b.world);
  return std::tie(a.method, a.seed) < std::tie(b.method, b.seed);
}

std::string trial_name(const TrialKey& key) {
  return key.world + "/" + key.method + "/seed-" + std::to_string(key.seed);
}

fs::path trial_dir(const fs::path& out, const TrialKey& key) {
  return out / key.world / key.method / ("seed-" + std::to_string(key.seed));
}

bool is_finished(const fs::path& out, const TrialKey& key) {
  std::error_code ec;
  return fs::is_regular_file(trial_dir(out, key) / "summary.json", ec);
}

void remove_staging(const fs::path& out, const TrialKey& key) {
  const fs::path dir = trial_dir(out, key);
  const std::string prefix = dir.filename().string() + ".partial-";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) == 0) stale.push_back(it->path());
  }
  for (const auto& p : stale) fs::remove_all(p, ec);
  if (fs::is_directory(dir, ec) && !is_finished(out, key)) fs::remove_all(dir, ec);
}

namespace {
// The coverage column of metrics.csv, scanned for the first rows at 0.90
// and 0.95 (the simulator's ground-truth coverage, sampled as it logs).
// metrics.csv's time is sim time; the result is on the exploration clock
// (from the first move), as exploration_time_s.
void read_coverage_times(const fs::path& file, TrialSummary& s) {
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line)) return;
  int time_col = -1, coverage_col = -1, col = 0;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ','); ++col) {
    if (name == "time_s") time_col = col;
    if (name == "coverage") coverage_col = col;
  }
  if (time_col < 0 || coverage_col < 0) throw InputError(file.string() + ": no time_s or coverage column");
  const double first_move_s = std::max(0.0, s.sim_time_s - s.exploration_time_s);
  for (size_t row_number = 2; std::getline(in, line) && !s.time_to_95_s; ++row_number) {
    std::stringstream row(line);
    double t = 0.0, coverage = 0.0;
    int read = 0;
    col = 0;
    for (std::string cell; std::getline(row, cell, ','); ++col) {
      if (col != time_col && col != coverage_col) continue;
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || *end != '\0')
        throw InputError(file.string() + ":" + std::to_string(row_number) + ": not a number: '" + cell + "'");
      (col == time_col ? t : coverage) = v;
      ++read;
    }
    if (read != 2) throw InputError(file.string() + ":" + std::to_string(row_number) + ": missing columns");
    t = std::max(0.0, t - first_move_s);
    if (!s.time_to_90_s && coverage >= 0.90) s.time_to_90_s = t;
    if (coverage >= 0.95) s.time_to_95_s = t;
  }
}
}  // namespace

namespace {

// A trial folder's format: run.json's format_version (folders without one are
// format 1); a newer format than this program reads is refused.
int trial_format(const fs::path& dir) {
  const fs::path file = dir / "run.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return 1;
  const Json j = read_json_file(file);
  const Json* v = find(j, "format_version");
  if (!v || !v->is_number_unsigned()) throw InputError(file.string() + ": key 'format_version' missing");
  const int format = static_cast<int>(std::min<uint64_t>(v->get<uint64_t>(), 1000000));
  if (format > apps::kRunFormatVersion)
    throw InputError(file.string() + ": run folder format " + std::to_string(format) + " is newer than this oto_bench reads (" +
                     std::to_string(apps::kRunFormatVersion) + "); use a newer oto_bench");
  return format;
}

}  // namespace

TrialSummary read_summary(const fs::path& out, const TrialKey& key) {
  trial_format(trial_dir(out, key));
  const fs::path file = trial_dir(out, key) / "summary.json";
  const Json j = read_json_file(file);
  TrialSummary s;
  s.key = key;
  const Json* status = find(j, "status");
  if (!status || !status->is_string()) throw InputError(file.string() + ": key 'status' missing");
  s.status = status->get<std::string>();
  s.exploration_time_s = number(j, "exploration_time_s", file);
  s.distance_m = number(j, "distance_m", file);
  s.coverage = number(j, "coverage", file);
  s.collisions = static_cast<int64_t>(number(j, "collisions", file));
  if (const Json* v = find(j, "explored_volume_m3"); v && v->is_number())
    s.explored_volume_m3 = v->get<double>();
  // Older runs lack sim_time_s; the exploration time is a lower bound of it.
  if (const Json* v = find(j, "sim_time_s"); v && v->is_number())
    s.sim_time_s = v->get<double>();
  else
    s.sim_time_s = s.exploration_time_s;
  if (const Json* v = find_path(j, "planner_ms.median"); v && v->is_number())
    s.planner_ms_median = v->get<double>();
  if (const Json* v = find_path(j, "frontier_update_ms.median"); v && v->is_number())
    s.frontier_update_ms_median = v->get<double>();
  read_coverage_times(trial_dir(out, key) / "metrics.csv", s);
  return s;
}

std::vector<TrialKey> find_finished(const fs::path& out) {
  std::vector<TrialKey> keys;
  for (const auto& world : subdirs(out)) {
    for (const auto& method : subdirs(world)) {
      for (const auto& seed : subdirs(method)) {
        const auto number = parse_seed_dir(seed.filename().string());
        if (!number) continue;
        std::error_code ec;
        if (!fs::is_regular_file(seed / "summary.json", ec)) continue;
        keys.push_back({world.filename().string(), method.filename().string(), *number});
      }
    }
  }
  std::sort(keys.begin(), keys.end(), trial_less);
  return keys;
}

}  // namespace oto::bench
