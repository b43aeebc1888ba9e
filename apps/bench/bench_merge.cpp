#include "bench_merge.hpp"

#include <unistd.h>

#include <algorithm>
#include <map>
#include <optional>

#include "bench_cap.hpp"
#include "bench_common.hpp"
#include "bench_layout.hpp"
#include "bench_spec.hpp"
#include "oto/apps/app_common.hpp"

namespace oto::bench {

namespace {

void add_unique(std::vector<std::string>& to, const std::vector<std::string>& from) {
  for (const auto& s : from)
    if (std::find(to.begin(), to.end(), s) == to.end()) to.push_back(s);
}

// One spec for DIR: the shards' common trials, seed base and cap factor, with
// all their worlds and methods. nullopt if no shard has a manifest.
std::optional<BenchSpec> merged_spec(const std::vector<fs::path>& shards) {
  std::optional<BenchSpec> spec;
  fs::path first;
  for (const auto& dir : shards) {
    const auto s = read_manifest(dir);
    if (!s) continue;
    if (!spec) {
      spec = *s;
      spec->shard.reset();
      first = dir;
      continue;
    }
    if (s->trials != spec->trials || s->seed_base != spec->seed_base ||
        s->cap_factor != spec->cap_factor)
      throw InputError(manifest_file(dir).string() +
                       ": trials, seed base or cap factor differ from " +
                       manifest_file(first).string());
    add_unique(spec->worlds, s->worlds);
    add_unique(spec->methods, s->methods);
  }
  return spec;
}

// src's files into dst (absent), staged beside it and renamed into place.
void link_trial(const fs::path& src, const fs::path& dst) {
  const fs::path staging = dst.string() + ".partial-merge-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(staging, ec);
  fs::create_directories(staging, ec);
  if (ec) throw InputError(staging.string() + ": cannot create: " + ec.message());
  for (fs::recursive_directory_iterator it(src, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path to = staging / fs::relative(it->path(), src);
    if (it->is_directory()) {
      fs::create_directories(to, ec);
    } else {
      std::error_code link_ec;
      fs::create_hard_link(it->path(), to, link_ec);
      if (link_ec) fs::copy_file(it->path(), to, ec);
    }
    if (ec) break;
  }
  if (!ec) {
    fs::remove_all(dst, ec);  // a folder without summary.json: stale
    fs::rename(staging, dst, ec);
  }
  if (ec) {
    std::error_code ignore;
    fs::remove_all(staging, ignore);
    throw InputError(dst.string() + ": cannot merge from " + src.string() + ": " + ec.message());
  }
}

}  // namespace

MergeCounts merge_shards(const fs::path& out, const std::vector<fs::path>& shards) {
  if (shards.empty()) throw apps::UsageError("merge: no shard folders given");
  std::error_code ec;
  for (const auto& dir : shards) {
    if (!fs::is_directory(dir, ec))
      throw apps::UsageError("merge: no such shard folder '" + dir.string() + "'");
    if (fs::exists(out, ec) && fs::equivalent(out, dir, ec))
      throw apps::UsageError("merge: --out '" + out.string() + "' is also a shard folder");
  }
  const auto spec = merged_spec(shards);

  // The first shard holding a trial provides it.
  std::map<std::string, std::pair<TrialKey, fs::path>> sources;
  std::vector<TrialKey> order;
  MergeCounts counts;
  for (const auto& dir : shards)
    for (const auto& k : find_finished(dir)) {
      if (sources.count(trial_name(k))) {
        ++counts.duplicates;
        continue;
      }
      sources[trial_name(k)] = {k, dir};
      order.push_back(k);
    }
  std::sort(order.begin(), order.end(), trial_less);

  std::vector<fs::path> all = {out};
  all.insert(all.end(), shards.begin(), shards.end());
  std::map<std::string, std::vector<uint64_t>> oto_seeds;
  for (const auto& k : order)
    if (k.method == kCapMethod) oto_seeds[k.world].push_back(k.seed);
  for (const auto& k : find_finished(out))
    if (k.method == kCapMethod) oto_seeds[k.world].push_back(k.seed);
  const double factor = spec ? spec->cap_factor : 2.0;
  std::map<std::string, std::optional<WorldCap>> caps;
  for (const auto& k : order)
    if (!caps.count(k.world))
      caps[k.world] = find_cap(all, k.world, spec ? seeds(*spec) : oto_seeds[k.world], factor);

  for (const auto& k : order) {
    if (is_finished(out, k)) {
      ++counts.kept;
      continue;
    }
    const fs::path& src = sources[trial_name(k)].second;
    const auto& cap = caps[k.world];
    if (k.method != kCapMethod && cap && !within_cap(read_summary(src, k), cap->cap_s)) {
      ++counts.past_cap;
      continue;
    }
    remove_staging(out, k);
    link_trial(trial_dir(src, k), trial_dir(out, k));
    ++counts.merged;
  }
  for (const auto& [world, cap] : caps)
    if (cap) write_cap_file(out, world, *cap, factor);
  if (spec) write_manifest(out, *spec);
  return counts;
}

}  // namespace oto::bench
