// oto_bench: the benchmark harness. Runs trials (world x method x seed) as
// independent oto_explore processes, several at a time, resumable and
// shardable, and reports them in the form of the paper's Table II.
//
//   oto_bench --worlds maze,indoor,garage --methods oto,tare --trials 10 --jobs 2 --out DIR
//   oto_bench merge --out DIR SHARD_DIR...
//   oto_bench report --out DIR
//   oto_bench baseline --out DIR > FILE.json
//   oto_bench check --out DIR --baseline FILE.json
//
// It links neither the simulator nor the planner: it only starts oto_explore
// and reads the folders it writes (see bench_run.hpp, bench_report.hpp).

#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench_check.hpp"
#include "bench_common.hpp"
#include "bench_merge.hpp"
#include "bench_process.hpp"
#include "bench_report.hpp"
#include "bench_run.hpp"
#include "bench_runlog.hpp"
#include "bench_spec.hpp"
#include "oto/apps/app_common.hpp"
#include "oto/apps/cli.hpp"

#ifndef OTO_SOURCE_DIR
#define OTO_SOURCE_DIR "."
#endif

namespace {

using namespace oto;
using namespace oto::bench;
using apps::UsageError;

const char* kFooter =
    "Worlds are names (worlds/NAME.yaml) or paths; methods are any that oto_explore --list-methods names, or\n"
    "method:NAME for --method method --config configs/NAME.yaml (or configs/ablation/NAME.yaml).\n"
    "Without a command, oto_bench runs a bench (oto_bench run --help shows its options).\n";

struct Args {
  std::string command = "run";
  std::optional<std::string> worlds, methods;
  std::optional<int> trials;
  std::optional<uint64_t> seed_base;
  std::optional<double> cap_factor;
  std::optional<Shard> shard;
  std::optional<Renders> renders;
  std::vector<std::string> configs, explore_args;
  std::vector<fs::path> caps_from, shards;
  int jobs = 1;
  bool resume = false, plots = true;
  fs::path out, oto_explore, baseline, oracle_from, repo = OTO_SOURCE_DIR;
  std::string command_line;  // for DIR/runs.md
  CheckLimits limits;
};

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 9 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash != std::string::npos && digits(text.substr(0, slash)) &&
      digits(text.substr(slash + 1))) {
    const Shard s{std::stoi(text.substr(0, slash)), std::stoi(text.substr(slash + 1))};
    if (s.index >= 1 && s.index <= s.count) return s;
  }
  throw UsageError("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
}

std::vector<std::string> split(const std::string& flag, const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) throw UsageError(flag + ": empty name in '" + text + "'");
    for (const auto& seen : out)
      if (seen == item) throw UsageError(flag + ": '" + item + "' given twice");
    out.push_back(item);
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// An option that may be absent (a resumed bench then keeps its manifest's value).
template <class T>
CLI::Option* add_optional(CLI::App& app, const std::string& flag, std::optional<T>& target,
                          const std::string& help) {
  return app.add_option_function<T>(flag, [&target](const T& v) { target = v; }, help);
}

// The options of a bench run.
struct RunStrings {
  std::string shard, renders;
  std::vector<fs::path> configs;
  fs::path cache_dir;
  bool no_render = false;
};

void add_run_options(CLI::App& run, Args& a, RunStrings& raw) {
  add_optional(run, "--worlds", a.worlds, "Worlds, comma-separated");
  add_optional(run, "--methods", a.methods, "Methods, comma-separated");
  add_optional(run, "--trials", a.trials, "Seeds per world and method")->check(CLI::Range(1, 100000));
  run.add_option("--jobs", a.jobs, "Trials at a time")->check(CLI::Range(1, 256))->capture_default_str();
  run.add_flag("--resume", a.resume, "Continue a bench in --out (its bench.json gives what is not on the command line)");
  add_optional(run, "--seed-base", a.seed_base, "The first trial's seed (then +1 per trial)");
  add_optional(run, "--cap-factor", a.cap_factor,
               "Each baseline trial's time limit: this factor times the world's longest oto trial")
      ->check(apps::positive_number());
  run.add_option("--shard", raw.shard, "Run the K-th of N equal parts of the trials")->type_name("K/N");
  run.add_option("--caps-from", a.caps_from, "Take the time limits from an earlier bench folder")
      ->type_name("DIR")->allow_extra_args(false)->take_all();
  apps::add_config_option(run, raw.configs);
  run.add_option("--oto-explore", a.oto_explore, "The oto_explore to run (default: the one beside oto_bench)");
  run.add_option("--renders", raw.renders,
                 "PNGs of each world and method's first seed (first, the default), every trial's (all) or none");
  run.add_flag("--no-render", raw.no_render, "The same as --renders none");
  apps::add_cache_dir_option(run, raw.cache_dir);
  run.add_option("--explore-arg", a.explore_args, "An argument passed on to every oto_explore; repeatable")
      ->type_name("ARG")->allow_extra_args(false)->take_all();
}

// CLI11 reads a value that starts with '-' as an option: `--explore-arg X` becomes `--explore-arg=X`.
std::vector<std::string> joined_explore_args(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--explore-arg" && i + 1 < argc)
      args.push_back(word + "=" + argv[++i]);
    else
      args.push_back(word);
  }
  return args;
}

// The command line; nothing when --help or --version ended the program.
std::optional<Args> parse(int argc, char** argv, int& exit_code) {
  Args a;
  RunStrings raw;
  auto app = apps::make_command_line(
      "oto_bench", "The benchmark harness: runs trials (world x method x seed) as oto_explore processes, several at "
                   "a time, resumable and shardable, and reports them in the form of the paper's Table II.");
  app->footer(kFooter);
  app->require_subcommand(0, 1);
  CLI::App* run = app->add_subcommand("run", "Run a bench into --out (the default command)");
  CLI::App* merge = app->add_subcommand("merge", "Merge shard folders into --out, then report");
  CLI::App* report = app->add_subcommand("report", "Write the report of the bench in --out again");
  CLI::App* baseline = app->add_subcommand("baseline", "Print the bench in --out as a regression baseline (JSON)");
  CLI::App* check = app->add_subcommand("check", "Compare the bench in --out with a baseline");
  add_run_options(*run, a, raw);
  for (CLI::App* sub : {run, merge, report, baseline, check}) {
    apps::add_out_option(*sub, a.out, "The bench folder")->required();
    sub->add_option("--repo", a.repo, "The repository (worlds/, configs/, scripts/)")->type_name("DIR")
        ->capture_default_str();
  }
  bool no_plots = false;
  for (CLI::App* sub : {run, merge, report}) sub->add_flag("--no-plots", no_plots, "No figures");
  merge->add_option("shards", a.shards, "The shard folders")->type_name("SHARD_DIR")->required();
  report->add_option("--oracle-from", a.oracle_from, "Take the oracle's trials from another bench folder")
      ->type_name("DIR");
  check->add_option("--baseline", a.baseline, "The baseline (oto_bench baseline's output)")->type_name("FILE.json")
      ->required();
  check->add_option("--min-coverage", a.limits.min_coverage, "The coverage every trial must reach")
      ->check(apps::positive_number() & CLI::Range(0.0, 1.0));
  check->add_option("--tolerance", a.limits.tolerance, "Relative tolerance on time and distance")
      ->check(apps::positive_number());

  std::vector<std::string> args = joined_explore_args(argc, argv);
  const auto commands = app->get_subcommands([](const CLI::App*) { return true; });
  const bool named = !args.empty() && std::any_of(commands.begin(), commands.end(),
                                                  [&](const CLI::App* c) { return c->get_name() == args[0]; });
  const bool asks = !args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "--version");
  if (args.empty()) throw UsageError("no arguments");
  if (!named && !asks) args.insert(args.begin(), "run");
  if (const auto rc = apps::parse_command_line(*app, args)) {
    exit_code = *rc;
    return std::nullopt;
  }
  for (CLI::App* sub : {run, merge, report, baseline, check})
    if (sub->parsed()) a.command = sub->get_name();
  a.plots = !no_plots;
  if (!raw.shard.empty()) a.shard = parse_shard(raw.shard);
  if (!raw.renders.empty()) a.renders = parse_renders(raw.renders);
  if (raw.no_render) a.renders = Renders::kNone;
  for (const auto& c : raw.configs) a.configs.push_back(c.string());
  if (!raw.cache_dir.empty())
    a.explore_args.insert(a.explore_args.begin(), {"--cache-dir", fs::absolute(raw.cache_dir).string()});
  a.command_line = apps::command_line_text(argc, argv);
  return a;
}

// Creates out and proves it writable, before anything runs.
void ensure_writable(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out, ec))
    throw UsageError("--out: cannot create folder '" + out.string() + "'" +
                     (ec ? ": " + ec.message() : ""));
  const fs::path probe = out / (".oto_bench-probe-" + std::to_string(::getpid()));
  FILE* f = std::fopen(probe.c_str(), "w");
  if (!f)
    throw UsageError("--out: cannot write to '" + out.string() + "': " + std::strerror(errno));
  std::fclose(f);
  fs::remove(probe, ec);
}

fs::path default_explore() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path("oto_explore") : self.parent_path() / "oto_explore";
}

// The bench's spec: the command line over the manifest when resuming.
BenchSpec make_spec(const Args& a) {
  BenchSpec spec;
  const auto manifest = a.resume ? read_manifest(a.out) : std::nullopt;
  if (manifest)
    spec = *manifest;
  else if (!a.worlds)
    throw UsageError("--worlds is required" +
                     std::string(a.resume ? " (no bench.json in --out to resume)" : ""));
  if (a.worlds) spec.worlds = split("--worlds", *a.worlds);
  if (a.methods)
    spec.methods = split("--methods", *a.methods);
  else if (!manifest)
    throw UsageError("--methods is required");
  if (a.trials)
    spec.trials = *a.trials;
  else if (!manifest)
    throw UsageError("--trials is required");
  if (a.seed_base) spec.seed_base = *a.seed_base;
  if (a.cap_factor) spec.cap_factor = *a.cap_factor;
  if (a.shard) spec.shard = a.shard;
  if (!a.configs.empty() || !manifest) {
    spec.configs.clear();
    for (const auto& c : a.configs) {
      std::error_code ec;
      if (!fs::is_regular_file(c, ec)) throw UsageError("--config: no such file '" + c + "'");
      spec.configs.push_back(fs::absolute(c).string());
    }
  }
  if (!a.explore_args.empty() || !manifest) spec.explore_args = a.explore_args;
  if (a.renders) spec.renders = *a.renders;
  return spec;
}

ReportCounts finish_report(const Args& a) {
  const fs::path paper = a.repo / "results" / "paper_table2.csv";
  const ReportCounts c = write_report(a.out, paper, a.oracle_from);
  std::printf("oto_bench: report of %zu trials in %s/table.md, table.csv, timing.csv", c.trials,
              a.out.c_str());
  if (c.past_cap)
    std::printf("; %zu trials ran past the cap (left out: --resume runs them again)", c.past_cap);
  if (c.missing) std::printf("; %zu trials not finished", c.missing);
  std::printf("\n");
  if (a.plots) make_plots(a.out, a.repo, paper, a.oracle_from);
  return c;
}

int run_command(const Args& a) {
  const fs::path explore = a.oto_explore.empty() ? default_explore() : a.oto_explore;
  if (::access(explore.c_str(), X_OK) != 0 || fs::is_directory(explore))
    throw UsageError("--oto-explore: cannot run '" + explore.string() + "'");
  BenchSpec spec = make_spec(a);
  const auto known = explore_methods(explore);
  std::map<std::string, World> worlds;
  for (const auto& w : spec.worlds) {
    World world = resolve_world(a.repo, w);
    if (worlds.count(world.name))
      throw UsageError("--worlds: two worlds named '" + world.name + "'");
    worlds[world.name] = world;
  }
  std::map<std::string, Variant> variants;
  for (const auto& m : spec.methods) {
    Variant v = resolve_variant(a.repo, m, known);
    if (variants.count(v.label))
      throw UsageError("--methods: two methods with the folder '" + v.label + "'");
    variants[v.label] = v;
  }
  for (const auto& d : a.caps_from)
    if (!fs::is_directory(d)) throw UsageError("--caps-from: no such folder '" + d.string() + "'");
  ensure_writable(a.out);

  // The trials take their planner profiles from the bench's repository
  // (unless OTO_CONFIG_DIR names a folder), as they take its worlds.
  const char* profiles_env = std::getenv("OTO_CONFIG_DIR");
  const fs::path profiles = profiles_env ? fs::path(profiles_env) : fs::absolute(a.repo / "configs");
  if (!profiles_env) ::setenv("OTO_CONFIG_DIR", profiles.c_str(), 1);

  RunOptions options;
  options.out = a.out;
  options.oto_explore = fs::absolute(explore);
  options.jobs = a.jobs;
  options.resume = a.resume;
  options.caps_from = a.caps_from;
  append_run_start(a.out, apps::this_machine(), repository_commit(a.repo), a.command_line, profiles);
  const auto started = std::chrono::steady_clock::now();
  const auto wall_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  int rc = 2;
  try {
    rc = run_bench(spec, worlds, variants, options);
  } catch (...) {
    append_run_end(a.out, wall_s(), 2);  // e.g. another oto_bench holds the folder
    throw;
  }
  append_run_end(a.out, wall_s(), rc);
  if (rc >= 128) return rc;  // interrupted: the finished trials stay, no report
  if (spec.shard) {
    std::printf(
        "oto_bench: shard %d/%d done; merge the shard folders with `oto_bench merge --out DIR "
        "SHARD_DIR...`\n",
        spec.shard->index, spec.shard->count);
    return rc;
  }
  finish_report(a);
  return rc;
}

int main_body(const Args& a) {
  if (a.command == "run") return run_command(a);
  std::error_code ec;
  if (a.command != "merge" && !fs::is_directory(a.out, ec))
    throw UsageError("--out: no such bench folder '" + a.out.string() + "'");
  if (a.command == "report") {
    ensure_writable(a.out);
    if (!a.oracle_from.empty() && !fs::is_directory(a.oracle_from, ec))
      throw UsageError("--oracle-from: no such bench folder '" + a.oracle_from.string() + "'");
    finish_report(a);
    return 0;
  }
  if (a.command == "merge") {
    for (const auto& d : a.shards)
      if (!fs::is_directory(d, ec))
        throw UsageError("merge: no such shard folder '" + d.string() + "'");
    ensure_writable(a.out);
    const MergeCounts c = merge_shards(a.out, a.shards);
    merge_runlogs(a.out, a.shards);
    std::printf(
        "oto_bench merge: %zu trials from %zu folders into %s (%zu already there, %zu duplicates, "
        "%zu not merged: ran past the cap)\n",
        c.merged, a.shards.size(), a.out.c_str(), c.kept, c.duplicates, c.past_cap);
    const ReportCounts r = finish_report(a);
    if (r.past_cap || r.missing) {
      std::printf("oto_bench merge: %zu trials to run: oto_bench --resume --out %s\n",
                  r.past_cap + r.missing, a.out.c_str());
      return 1;
    }
    return 0;
  }
  if (a.command == "baseline") {
    std::fputs(baseline_json(a.out).c_str(), stdout);
    return 0;
  }
  return check_bench(a.out, a.baseline, a.limits);
}

}  // namespace

int main(int argc, char** argv) {
  return apps::guarded_main<InputError>("oto_bench", [&] {
    int exit_code = 0;
    const auto args = parse(argc, argv, exit_code);
    return args ? main_body(*args) : exit_code;
  });
}
