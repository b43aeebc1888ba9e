#pragma once
// What a bench runs: worlds, method variants and seeds, as given on the
// command line and as kept in DIR/bench.json (the manifest a bench writes at
// its start, read back by --resume, merge and report).
//
// A world is a name (worlds/<name>.yaml in the repository) or a path to a
// world YAML. A method is one oto_explore accepts, or a variant
// `method:NAME` = `--method method --config configs/NAME.yaml` (or
// configs/ablation/NAME.yaml, as scripts/run_series.sh spells it; or a path
// ending in .yaml); its folder is the variant with ':' and '/' turned into
// '-' (oto:ablation/no_refinement -> oto-ablation-no_refinement).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench_layout.hpp"

namespace oto::bench {

struct Shard {
  int index = 1;  // K of K/N, 1-based
  int count = 1;  // N
};

// Which trials write their PNG renders (oto_explore without --no-render).
// The figures use each world and method's first seed only, and a render
// takes seconds (OSMesa, a few hundred MB), so by default only those render.
enum class Renders { kFirstSeed, kAll, kNone };
std::optional<Renders> renders_from_name(const std::string& name);  // "first", "all", "none"
Renders parse_renders(const std::string& text);  // of --renders; UsageError if not a name
std::string renders_name(Renders r);

struct BenchSpec {
  std::vector<std::string> worlds;   // as given
  std::vector<std::string> methods;  // as given
  int trials = 0;
  uint64_t seed_base = 1;
  double cap_factor = 2.0;
  std::vector<std::string> configs;       // absolute paths, passed to every run
  std::vector<std::string> explore_args;  // passed to every run
  std::optional<Shard> shard;             // the part of the trials this folder runs
  Renders renders = Renders::kFirstSeed;
};

// Whether the trial of this seed renders.
bool renders_seed(const BenchSpec& spec, uint64_t seed);

struct World {
  std::string name;  // folder name
  fs::path yaml;
};

struct Variant {
  std::string label;   // folder name
  std::string method;  // oto_explore --method
  fs::path config;     // the variant's config file, or empty
};

std::vector<uint64_t> seeds(const BenchSpec& spec);
std::string world_name(const std::string& given);
std::string variant_label(const std::string& given);

// Throw apps::UsageError naming --worlds / --methods. known_methods is what
// oto_explore accepts (empty: not known, any name is passed through).
World resolve_world(const fs::path& repo, const std::string& given);
Variant resolve_variant(const fs::path& repo, const std::string& given,
                        const std::vector<std::string>& known_methods);

// Every trial of the spec in trial order; a trial's position is its index
// for --shard.
std::vector<TrialKey> all_trials(const BenchSpec& spec);
bool in_shard(size_t index, const Shard& shard);

fs::path manifest_file(const fs::path& out);
void write_manifest(const fs::path& out, const BenchSpec& spec);
// nullopt if out has no manifest; throws InputError if it is malformed.
std::optional<BenchSpec> read_manifest(const fs::path& out);

}  // namespace oto::bench
