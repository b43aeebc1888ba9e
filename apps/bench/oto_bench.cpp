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
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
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

#ifndef OTO_SOURCE_DIR
#define OTO_SOURCE_DIR "."
#endif

namespace {

using namespace oto;
using namespace oto::bench;
using apps::UsageError;

const char* kUsage =
    "usage: oto_bench --worlds W,... --methods M,... --trials N --out DIR [--jobs N] [--resume]\n"
    "                 [--shard K/N] [--cap-factor F] [--caps-from DIR]... [--config FILE.yaml]...\n"
    "                 [--oto-explore PATH] [--seed-base S] [--renders first|all|none] [--no-render]\n"
    "                 [--cache-dir DIR] [--explore-arg ARG]... [--no-plots] [--repo DIR]\n"
    "       oto_bench merge --out DIR SHARD_DIR... [--no-plots] [--repo DIR]\n"
    "       oto_bench report --out DIR [--oracle-from DIR] [--no-plots] [--repo DIR]\n"
    "       oto_bench baseline --out DIR > FILE.json\n"
    "       oto_bench check --out DIR --baseline FILE.json [--min-coverage C] [--tolerance T]\n"
    "worlds: names (worlds/NAME.yaml) or paths; methods: any oto_explore accepts, or\n"
    "method:NAME for --method method --config configs/NAME.yaml (or configs/ablation/NAME.yaml)\n"
    "renders: PNGs of each world and method's first seed (the figures' ones, default), every\n"
    "trial's, or none (--no-render)\n";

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

long long parse_int(const std::string& flag, const std::string& text, long long min) {
  size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || v < min)
    throw UsageError(flag + ": expected an integer >= " + std::to_string(min) + ", got '" + text +
                     "'");
  return v;
}

double parse_positive(const std::string& flag, const std::string& text) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(v > 0) || v > 1e6)
    throw UsageError(flag + ": expected a positive number, got '" + text + "'");
  return v;
}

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

// An option of a bench run (oto_bench [run]); false if flag is none.
template <class Value>
bool parse_run_option(const std::string& flag, Value&& value, Args& a) {
  if (flag == "--worlds") {
    a.worlds = value();
  } else if (flag == "--methods") {
    a.methods = value();
  } else if (flag == "--trials") {
    a.trials = static_cast<int>(parse_int(flag, value(), 1));
  } else if (flag == "--jobs") {
    a.jobs = static_cast<int>(parse_int(flag, value(), 1));
  } else if (flag == "--seed-base") {
    a.seed_base = static_cast<uint64_t>(parse_int(flag, value(), 0));
  } else if (flag == "--cap-factor") {
    a.cap_factor = parse_positive(flag, value());
  } else if (flag == "--shard") {
    a.shard = parse_shard(value());
  } else if (flag == "--resume") {
    a.resume = true;
  } else if (flag == "--config") {
    a.configs.push_back(value());
  } else if (flag == "--caps-from") {
    a.caps_from.emplace_back(value());
  } else if (flag == "--oto-explore") {
    a.oto_explore = value();
  } else if (flag == "--renders") {
    a.renders = parse_renders(value());
  } else if (flag == "--no-render") {
    a.renders = Renders::kNone;
  } else if (flag == "--cache-dir") {
    a.explore_args.insert(a.explore_args.end(), {"--cache-dir", fs::absolute(value()).string()});
  } else if (flag == "--explore-arg") {
    a.explore_args.push_back(value());
  } else {
    return false;
  }
  return true;
}

Args parse(int argc, char** argv) {
  Args a;
  if (argc < 2) throw UsageError("no arguments (oto_bench --help shows the usage)");
  int i = 1;
  if (argc > 1) {
    const std::string first = argv[1];
    if (first == "run" || first == "merge" || first == "report" || first == "baseline" ||
        first == "check") {
      a.command = first;
      i = 2;
    }
  }
  const bool run = a.command == "run";
  for (; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(flag + ": missing value");
      return argv[++i];
    };
    auto only = [&](bool allowed) {
      if (!allowed) throw UsageError(flag + ": not an option of 'oto_bench " + a.command + "'");
    };
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      std::exit(0);
    }
    // Options of every command.
    if (flag == "--out") {
      a.out = value();
      continue;
    }
    if (flag == "--repo") {
      a.repo = value();
      continue;
    }
    if (flag == "--no-plots") {
      only(run || a.command == "merge" || a.command == "report");
      a.plots = false;
      continue;
    }
    if (flag == "--oracle-from") {
      only(a.command == "report");
      a.oracle_from = value();
      continue;
    }
    if (flag == "--baseline" || flag == "--min-coverage" || flag == "--tolerance") {
      only(a.command == "check");
      if (flag == "--baseline")
        a.baseline = value();
      else if (flag == "--min-coverage")
        a.limits.min_coverage = parse_positive(flag, value());
      else
        a.limits.tolerance = parse_positive(flag, value());
      continue;
    }
    if (!run) {
      if (a.command == "merge" && flag.rfind("--", 0) != 0) {
        a.shards.emplace_back(flag);
        continue;
      }
      throw UsageError("unknown argument '" + flag + "' for 'oto_bench " + a.command + "'");
    }
    // Options of a bench run.
    if (!parse_run_option(flag, value, a)) throw UsageError("unknown argument '" + flag + "'");
  }
  if (a.out.empty()) throw UsageError("--out is required");
  if (a.command == "check" && a.baseline.empty()) throw UsageError("--baseline is required");
  if (a.jobs > 256) throw UsageError("--jobs: at most 256, got " + std::to_string(a.jobs));
  if (a.trials && *a.trials > 100000) throw UsageError("--trials: at most 100000");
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

  RunOptions options;
  options.out = a.out;
  options.oto_explore = fs::absolute(explore);
  options.jobs = a.jobs;
  options.resume = a.resume;
  options.caps_from = a.caps_from;
  append_run_start(a.out, this_machine(), repository_commit(a.repo), a.command_line);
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
  return apps::guarded_main<InputError>("oto_bench", "",
                                        [&] {
                                          Args a = parse(argc, argv);
                                          for (int i = 0; i < argc; ++i) {
                                            if (i > 0) a.command_line += ' ';
                                            a.command_line += argv[i];
                                          }
                                          return main_body(a);
                                        });
}
