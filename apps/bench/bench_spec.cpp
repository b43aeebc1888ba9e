#include "bench_spec.hpp"

#include <algorithm>

#include "bench_common.hpp"
#include "bench_json.hpp"
#include "oto/apps/provenance.hpp"
#include "oto/apps/world_arg.hpp"
#include "oto/json/writer.hpp"
#include "oto/apps/app_common.hpp"

namespace oto::bench {

namespace {

using apps::UsageError;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Folder names stay portable and unambiguous.
bool plain_name(const std::string& s) {
  return !s.empty() && s[0] != '.' && s[0] != '-' &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") ==
             std::string::npos;
}

std::vector<std::string> strings(const Json& j, const char* key, const fs::path& file) {
  const Json* v = find(j, key);
  if (!v || !v->is_array())
    throw InputError(file.string() + ": key '" + key + "' missing or not a list");
  std::vector<std::string> out;
  for (const Json& item : *v) {
    if (!item.is_string())
      throw InputError(file.string() + ": key '" + key + "' holds a non-string");
    out.push_back(item.get<std::string>());
  }
  return out;
}

json::Array string_array(const std::vector<std::string>& items) {
  json::Array out;
  for (const auto& item : items) out.push(item);
  return out;
}

}  // namespace

std::vector<uint64_t> seeds(const BenchSpec& spec) {
  std::vector<uint64_t> out;
  for (int k = 0; k < spec.trials; ++k) out.push_back(spec.seed_base + static_cast<uint64_t>(k));
  return out;
}

std::string world_name(const std::string& given) {
  return apps::is_world_path(given) ? fs::path(given).stem().string() : given;
}

std::string variant_label(const std::string& given) {
  const size_t colon = given.find(':');
  if (colon == std::string::npos) return given;
  std::string rest = given.substr(colon + 1);
  if (ends_with(rest, ".yaml")) rest = fs::path(rest).stem().string();
  std::replace(rest.begin(), rest.end(), '/', '-');
  return given.substr(0, colon) + "-" + rest;
}

World resolve_world(const fs::path& repo, const std::string& given) {
  World w;
  w.name = world_name(given);
  w.yaml = apps::world_file(given, repo / "worlds", "--worlds");
  if (!plain_name(w.name) || w.name == "logs" || w.name == "plots")
    throw UsageError("--worlds: world name '" + w.name + "' cannot be a folder name here");
  return w;
}

Variant resolve_variant(const fs::path& repo, const std::string& given,
                        const std::vector<std::string>& known_methods) {
  Variant v;
  const size_t colon = given.find(':');
  v.method = given.substr(0, colon);
  v.label = variant_label(given);
  if (!plain_name(v.method) || !plain_name(v.label))
    throw UsageError("--methods: '" + given + "' is not a method name");
  if (!known_methods.empty() &&
      std::find(known_methods.begin(), known_methods.end(), v.method) == known_methods.end()) {
    std::string list;
    for (const auto& m : known_methods) list += (list.empty() ? "" : ", ") + m;
    throw UsageError("--methods: unknown method '" + v.method + "' (oto_explore accepts " + list +
                     ")");
  }
  if (colon == std::string::npos) return v;
  const std::string rest = given.substr(colon + 1);
  std::vector<fs::path> candidates;
  if (ends_with(rest, ".yaml"))
    candidates.push_back(fs::absolute(rest));
  else
    candidates = {repo / "configs" / (rest + ".yaml"),
                  repo / "configs" / "ablation" / (rest + ".yaml")};
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) {
      v.config = c;
      return v;
    }
  }
  throw UsageError("--methods: variant '" + given + "': no config file " +
                   candidates.front().string());
}

std::vector<TrialKey> all_trials(const BenchSpec& spec) {
  std::vector<TrialKey> keys;
  for (const auto& w : spec.worlds)
    for (const auto& m : spec.methods)
      for (const uint64_t s : seeds(spec)) keys.push_back({world_name(w), variant_label(m), s});
  std::sort(keys.begin(), keys.end(), trial_less);
  return keys;
}

std::optional<Renders> renders_from_name(const std::string& name) {
  for (const Renders r : {Renders::kFirstSeed, Renders::kAll, Renders::kNone})
    if (name == renders_name(r)) return r;
  return std::nullopt;
}

Renders parse_renders(const std::string& text) {
  if (const auto r = renders_from_name(text)) return *r;
  throw UsageError("--renders: '" + text + "' is not first, all or none");
}

std::string renders_name(Renders r) {
  switch (r) {
    case Renders::kFirstSeed: return "first";
    case Renders::kAll: return "all";
    case Renders::kNone: return "none";
  }
  return "first";
}

bool renders_seed(const BenchSpec& spec, uint64_t seed) {
  return spec.renders == Renders::kAll ||
         (spec.renders == Renders::kFirstSeed && seed == spec.seed_base);
}

bool in_shard(size_t index, const Shard& shard) {
  return static_cast<int>(index % static_cast<size_t>(shard.count)) == shard.index - 1;
}

fs::path manifest_file(const fs::path& out) { return out / "bench.json"; }

void write_manifest(const fs::path& out, const BenchSpec& spec) {
  json::Object j;
  j.add("format_version", apps::kBenchFormatVersion)
      .add("worlds", string_array(spec.worlds))
      .add("methods", string_array(spec.methods))
      .add("trials", spec.trials)
      .add("seed_base", spec.seed_base)
      .add("cap_factor", spec.cap_factor, 6)
      .add("configs", string_array(spec.configs))
      .add("explore_args", string_array(spec.explore_args))
      .add("renders", renders_name(spec.renders));
  if (spec.shard)
    j.add("shard", json::Array().push(int64_t{spec.shard->index}).push(int64_t{spec.shard->count}));
  write_text_atomic(manifest_file(out), j.str() + "\n");
}

std::optional<BenchSpec> read_manifest(const fs::path& out) {
  const fs::path file = manifest_file(out);
  std::error_code ec;
  if (!fs::exists(file, ec)) return {};
  const Json j = read_json_file(file);
  // Benches from before the key are format 1, read as they are.
  if (const Json* v = find(j, "format_version")) {
    if (!v->is_number_unsigned()) throw InputError(file.string() + ": key 'format_version' is not a number");
    if (v->get<uint64_t>() > static_cast<uint64_t>(apps::kBenchFormatVersion))
      throw InputError(file.string() + ": bench folder format " + std::to_string(v->get<uint64_t>()) +
                       " is newer than this oto_bench reads (" + std::to_string(apps::kBenchFormatVersion) +
                       "); use a newer oto_bench");
  }
  BenchSpec spec;
  spec.worlds = strings(j, "worlds", file);
  spec.methods = strings(j, "methods", file);
  spec.configs = strings(j, "configs", file);
  spec.explore_args = strings(j, "explore_args", file);
  const Json* trials = find(j, "trials");
  const Json* base = find(j, "seed_base");
  const Json* factor = find(j, "cap_factor");
  if (!trials || !trials->is_number_unsigned() || trials->get<uint64_t>() < 1 || trials->get<uint64_t>() > 100000 ||
      !base || !base->is_number_unsigned() || !factor || !factor->is_number() || !(factor->get<double>() > 0))
    throw InputError(file.string() + ": trials, seed_base or cap_factor missing or invalid");
  spec.trials = static_cast<int>(trials->get<uint64_t>());
  spec.seed_base = base->get<uint64_t>();
  spec.cap_factor = factor->get<double>();
  // Benches from before the key: every trial rendered, or none with
  // --no-render among the arguments passed on (now this key's "none").
  if (const Json* renders = find(j, "renders")) {
    const auto r = renders->is_string() ? renders_from_name(renders->get<std::string>()) : std::nullopt;
    if (!r) throw InputError(file.string() + ": key 'renders' is not \"first\", \"all\" or \"none\"");
    spec.renders = *r;
  } else {
    auto& args = spec.explore_args;
    const auto kept_end = std::remove(args.begin(), args.end(), std::string("--no-render"));
    spec.renders = kept_end == args.end() ? Renders::kAll : Renders::kNone;
    args.erase(kept_end, args.end());
  }
  if (const Json* shard = find(j, "shard")) {
    if (!shard->is_array() || shard->size() != 2 || !(*shard)[0].is_number_integer() ||
        !(*shard)[1].is_number_integer() || (*shard)[1].get<int64_t>() > 1000000)
      throw InputError(file.string() + ": key 'shard' is not [K, N]");
    spec.shard = Shard{static_cast<int>((*shard)[0].get<int64_t>()), static_cast<int>((*shard)[1].get<int64_t>())};
    if (spec.shard->index < 1 || spec.shard->index > spec.shard->count)
      throw InputError(file.string() + ": key 'shard' is not [K, N] with 1 <= K <= N");
  }
  return spec;
}

}  // namespace oto::bench
