#include "bench_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "bench_cap.hpp"
#include "bench_common.hpp"
#include "bench_layout.hpp"
#include "bench_process.hpp"
#include "bench_runlog.hpp"
#include "bench_spec.hpp"

namespace oto::bench {

namespace {

constexpr const char* kOracleMethod = "oracle";

// A statistic over trials; a lower bound when trials stopped at the time cap
// (their true time and distance are larger): shown as ">X" as in Table II.
struct Cell {
  double value = 0.0;
  bool at_least = false;
  std::string show(int decimals) const {
    std::string s = at_least ? ">" : "";
    return s += fixed(value, decimals);
  }
};

struct Stats {
  Cell avg, max, min;
};

bool capped(const TrialSummary& t) { return t.status == "time_cap"; }

Stats stats(const std::vector<TrialSummary>& trials, double TrialSummary::*field) {
  Stats s;
  double sum = 0.0;
  bool any_capped = false;
  s.max.value = trials.front().*field;
  s.min.value = trials.front().*field;
  for (const auto& t : trials) {
    sum += t.*field;
    any_capped = any_capped || capped(t);
    s.max.value = std::max(s.max.value, t.*field);
    s.min.value = std::min(s.min.value, t.*field);
  }
  s.avg = {sum / static_cast<double>(trials.size()), any_capped};
  s.max.at_least = any_capped;
  // The minimum is exact if a trial that finished attains it.
  s.min.at_least = std::none_of(trials.begin(), trials.end(), [&](const TrialSummary& t) {
    return !capped(t) && t.*field == s.min.value;
  });
  return s;
}

std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Group {
  std::string world, method;
  std::vector<TrialSummary> trials;  // in seed order

  Stats time() const { return stats(trials, &TrialSummary::exploration_time_s); }
  Stats distance() const { return stats(trials, &TrialSummary::distance_m); }
  std::map<std::string, int> statuses() const {
    std::map<std::string, int> n;
    for (const auto& t : trials) ++n[t.status];
    return n;
  }
  double coverage_mean() const {
    double sum = 0.0;
    for (const auto& t : trials) sum += t.coverage;
    return sum / static_cast<double>(trials.size());
  }
  double coverage_min() const {
    double m = trials.front().coverage;
    for (const auto& t : trials) m = std::min(m, t.coverage);
    return m;
  }
  int64_t collisions() const {
    int64_t n = 0;
    for (const auto& t : trials) n += t.collisions;
    return n;
  }
  // Median of an optional field over the trials that have it, and how many do.
  std::pair<std::optional<double>, size_t> reached(std::optional<double> TrialSummary::*field) const {
    std::vector<double> v;
    for (const auto& t : trials)
      if (t.*field) v.push_back(*(t.*field));
    return {median(v), v.size()};
  }
  std::optional<double> timing(std::optional<double> TrialSummary::*field) const { return reached(field).first; }
};

std::string opt(const std::optional<double>& v, int decimals) {
  return v ? fixed(*v, decimals) : "–";
}

// The paper's Table II rows (results/paper_table2.csv): cells kept as text.
struct PaperRow {
  std::string scene, world, paper_method, method;
  std::string time[3], distance[3];  // avg, max, min
};

std::vector<PaperRow> read_paper(const fs::path& file) {
  std::vector<PaperRow> rows;
  std::ifstream in(file);
  bool header = true;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (f.size() != 10) throw InputError(file.string() + ": expected 10 columns in '" + line + "'");
    rows.push_back({f[0], f[1], f[2], f[3], {f[4], f[5], f[6]}, {f[7], f[8], f[9]}});
  }
  return rows;
}

std::optional<double> paper_number(const std::string& cell) {
  if (cell.empty() || cell[0] == '>' || cell == "-") return {};
  return std::stod(cell);
}

// OTO/TARE of two averages; ">"/"<" when one side is a lower bound.
std::string ratio(const Cell& oto, const Cell& tare) {
  if (oto.at_least && tare.at_least) return "–";
  return std::string(oto.at_least    ? ">"
                     : tare.at_least ? "<"
                                     : "") +
         fixed(oto.value / tare.value, 3);
}

std::string paper_ratio(const std::string& oto, const std::string& tare) {
  const auto a = paper_number(oto), b = paper_number(tare);
  return a && b ? fixed(*a / *b, 3) : "–";
}

std::string statuses_text(const std::map<std::string, int>& n) {
  std::string s;
  for (const auto& [status, count] : n)
    s += (s.empty() ? "" : ", ") + status + " " + std::to_string(count);
  return s;
}

std::string comparison(const std::vector<Group>& groups, const fs::path& paper_csv) {
  std::error_code ec;
  if (!fs::is_regular_file(paper_csv, ec))
    return "No paper table (" + paper_csv.string() + " not found).\n";
  const auto paper = read_paper(paper_csv);
  const auto find_paper = [&](const std::string& w, const std::string& m) -> const PaperRow* {
    for (const auto& r : paper)
      if (r.world == w && r.method == m) return &r;
    return nullptr;
  };
  const auto find_ours = [&](const std::string& w, const std::string& m) -> const Group* {
    for (const auto& g : groups)
      if (g.world == w && g.method == m) return &g;
    return nullptr;
  };
  std::string md =
      "Ours beside the paper's Table II (`\\label{result}`, copied into results/paper_table2.csv; "
      "Scene1 = maze, Scene2 = indoor, Scene3 = garage, Proposed = oto). Cells: avg (min–max).\n\n"
      "| world | method | time s, ours | time s, paper | distance m, ours | distance m, paper |\n"
      "|---|---|---|---|---|---|\n";
  std::set<std::string, decltype(&world_less)> worlds(&world_less);
  for (const auto& g : groups) {
    const PaperRow* p = find_paper(g.world, g.method);
    if (!p) continue;
    worlds.insert(g.world);
    const Stats t = g.time(), d = g.distance();
    md += "| " + g.world + " (" + p->scene + ") | " + g.method + " (" + p->paper_method + ") | " +
          t.avg.show(1) + " (" + t.min.show(1) + "–" + t.max.show(1) + ") | " + p->time[0] + " (" +
          p->time[2] + "–" + p->time[1] + ") | " + d.avg.show(1) + " (" + d.min.show(1) + "–" +
          d.max.show(1) + ") | " + p->distance[0] + " (" + p->distance[2] + "–" + p->distance[1] +
          ") |\n";
  }
  if (worlds.empty())
    return "No world of this bench is in the paper's Table II (maze, indoor, garage).\n";
  md +=
      "\nOTO/TARE (ratio of the averages; < 1: OTO is faster / shorter):\n\n"
      "| world | time, ours | time, paper | distance, ours | distance, paper "
      "|\n|---|---|---|---|---|\n";
  for (const auto& w : worlds) {
    const Group* oto = find_ours(w, "oto");
    const Group* tare = find_ours(w, "tare");
    const PaperRow* po = find_paper(w, "oto");
    const PaperRow* pt = find_paper(w, "tare");
    if (!po || !pt) continue;
    const std::string t = oto && tare ? ratio(oto->time().avg, tare->time().avg) : "–";
    const std::string d = oto && tare ? ratio(oto->distance().avg, tare->distance().avg) : "–";
    md += "| " + w + " | " + t + " | " + paper_ratio(po->time[0], pt->time[0]) + " | " + d + " | " +
          paper_ratio(po->distance[0], pt->distance[0]) + " |\n";
  }
  return md;
}

// Each method's average distance and time as a multiple of the oracle's on
// the same world ("" when no world has oracle trials).
std::string against_oracle(const std::vector<Group>& groups) {
  std::string rows;
  for (const auto& o : groups) {
    if (o.method != kOracleMethod) continue;
    const Stats od = o.distance(), ot = o.time();
    for (const auto& g : groups)
      if (g.world == o.world && g.method != kOracleMethod)
        rows += "| " + g.world + " | " + g.method + " | " + ratio(g.distance().avg, od.avg) + " | " +
                ratio(g.time().avg, ot.avg) + " |\n";
  }
  if (rows.empty()) return "";
  return "The oracle (`--method oracle`) drives a route planned on the true mesh: viewpoints covering "
         "95 % of the observable surface and 80 % of each named region, ordered by the ATSP solver. Each method's average as a multiple "
         "of the oracle's (\">\": the method's trials hit the time cap).\n\n"
         "| world | method | distance / oracle | time / oracle |\n|---|---|---|---|\n" +
         rows;
}

// The oracle trials of another bench folder join the groups (and the trial
// rows) for the worlds of this report that have none of their own; returns
// the line table.md says about them ("" if none came).
std::string add_oracle_from(const fs::path& from, const std::set<std::string, decltype(&world_less)>& worlds,
                            std::vector<Group>& groups, std::vector<std::pair<TrialSummary, bool>>& rows,
                            ReportCounts& counts) {
  if (from.empty()) return "";
  std::set<std::string> have;
  for (const auto& g : groups)
    if (g.method == kOracleMethod) have.insert(g.world);
  size_t taken = 0;
  for (const auto& k : find_finished(from)) {
    if (k.method != kOracleMethod || have.count(k.world) || !worlds.count(k.world)) continue;
    const TrialSummary s = read_summary(from, k);
    rows.emplace_back(s, true);
    ++counts.trials;
    ++taken;
    const auto it = std::find_if(groups.begin(), groups.end(),
                                 [&](const Group& g) { return g.world == k.world && g.method == k.method; });
    if (it != groups.end())
      it->trials.push_back(s);
    else
      groups.push_back({k.world, k.method, {s}});
  }
  std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) {
    if (a.world != b.world) return world_less(a.world, b.world);
    return a.method < b.method;
  });
  if (taken == 0) return "";
  return "The oracle's " + std::to_string(taken) + " trials come from the bench folder " + from.string() +
         " (its route and drive do not depend on the seed, only the sensor noise does).\n\n";
}

// The finished trials of a bench folder, sorted into the tables' groups.
struct Collected {
  std::optional<BenchSpec> spec;
  double factor = 2.0;
  std::set<std::string, decltype(&world_less)> worlds{&world_less};
  std::map<std::string, std::vector<uint64_t>> oto_seeds;  // per world, its oto trials' seeds
  std::map<std::string, std::optional<WorldCap>> caps;
  std::vector<Group> groups;
  std::vector<std::pair<TrialSummary, bool>> rows;  // trial, in the tables
  std::string left_out, missing, oracle_note;
  ReportCounts counts;
};

Collected collect(const fs::path& out, const fs::path& oracle_from) {
  Collected c;
  c.spec = read_manifest(out);
  c.factor = c.spec ? c.spec->cap_factor : 2.0;
  const auto keys = find_finished(out);
  // Each world's cap, from its oto trials (the manifest's seeds, else those present).
  for (const auto& k : keys)
    if (k.method == kCapMethod) c.oto_seeds[k.world].push_back(k.seed);
  for (const auto& k : keys) c.worlds.insert(k.world);
  if (c.spec)
    for (const auto& w : c.spec->worlds) c.worlds.insert(world_name(w));
  for (const auto& w : c.worlds) c.caps[w] = find_cap({out}, w, c.spec ? seeds(*c.spec) : c.oto_seeds[w], c.factor);

  for (const auto& k : keys) {
    const TrialSummary s = read_summary(out, k);
    const auto& cap = c.caps[k.world];
    const bool in = k.method == kCapMethod || !cap || within_cap(s, cap->cap_s);
    c.rows.emplace_back(s, in);
    if (!in) {
      ++c.counts.past_cap;
      c.left_out += "- " + trial_name(k) + ": status " + s.status + " at " + fixed(s.sim_time_s, 1) +
                    " s sim time, not what the cap of " + fixed(cap->cap_s, 1) + " s gives\n";
      continue;
    }
    ++c.counts.trials;
    if (c.groups.empty() || c.groups.back().world != k.world || c.groups.back().method != k.method)
      c.groups.push_back({k.world, k.method, {}});
    c.groups.back().trials.push_back(s);
  }
  c.oracle_note = add_oracle_from(oracle_from, c.worlds, c.groups, c.rows, c.counts);
  if (c.spec) {
    const auto expected = all_trials(*c.spec);
    for (size_t i = 0; i < expected.size(); ++i) {
      const TrialKey& k = expected[i];
      if ((c.spec->shard && !in_shard(i, *c.spec->shard)) || is_finished(out, k)) continue;
      ++c.counts.missing;
      c.missing += "- " + trial_name(k) + "\n";
    }
  }
  return c;
}

// When coverage first reached 0.90 and 0.95: the markdown rows and the CSV.
std::pair<std::string, std::string> coverage_times(const std::vector<Group>& groups) {
  std::string rows, csv = "world,method,trials,reached_90,time_to_90_median_s,reached_95,time_to_95_median_s\n";
  for (const auto& g : groups) {
    const auto [t90, n90] = g.reached(&TrialSummary::time_to_90_s);
    const auto [t95, n95] = g.reached(&TrialSummary::time_to_95_s);
    const std::string n = std::to_string(g.trials.size());
    rows += "| " + g.world + " | " + g.method + " | " + opt(t90, 1) + " | " + std::to_string(n90) + "/" + n + " | " +
            opt(t95, 1) + " | " + std::to_string(n95) + "/" + n + " |\n";
    csv += g.world + "," + g.method + "," + n + "," + std::to_string(n90) + "," + (t90 ? fixed(*t90, 3) : "") + "," +
           std::to_string(n95) + "," + (t95 ? fixed(*t95, 3) : "") + "\n";
  }
  return {rows, csv};
}

// Table II: table.csv, timing.csv and the markdown rows.
struct MainTable {
  std::string csv =
      "world,method,trials,time_avg_s,time_max_s,time_min_s,"
      "distance_avg_m,distance_max_m,distance_min_m,coverage_mean,coverage_min,collisions,"
      "complete,stuck,time_cap,other_status,cap_s\n";
  std::string timing = "world,method,trials,planner_ms_median,frontier_update_ms_median\n";
  std::string md_rows;
};

MainTable main_table(const std::vector<Group>& groups, std::map<std::string, std::optional<WorldCap>>& caps) {
  MainTable m;
  for (const auto& g : groups) {
    const Stats t = g.time(), d = g.distance();
    const auto st = g.statuses();
    const auto count = [&](const char* status) {
      const auto it = st.find(status);
      return it == st.end() ? 0 : it->second;
    };
    const int complete = count("complete"), stuck = count("stuck"), timecap = count("time_cap");
    int other = 0;
    for (const auto& [name, n] : st) other += (name != "complete" && name != "stuck" && name != "time_cap") ? n : 0;
    const auto& cap = caps[g.world];
    const std::string cap_text = cap && g.method != kCapMethod ? fixed(cap->cap_s, 3) : "";
    m.csv += g.world + "," + g.method + "," + std::to_string(g.trials.size()) + "," + fixed(t.avg.value, 3) + "," +
             fixed(t.max.value, 3) + "," + fixed(t.min.value, 3) + "," + fixed(d.avg.value, 3) + "," +
             fixed(d.max.value, 3) + "," + fixed(d.min.value, 3) + "," + fixed(g.coverage_mean(), 6) + "," +
             fixed(g.coverage_min(), 6) + "," + std::to_string(g.collisions()) + "," + std::to_string(complete) +
             "," + std::to_string(stuck) + "," + std::to_string(timecap) + "," + std::to_string(other) + "," +
             cap_text + "\n";
    const auto planner = g.timing(&TrialSummary::planner_ms_median);
    const auto frontier = g.timing(&TrialSummary::frontier_update_ms_median);
    m.timing += g.world + "," + g.method + "," + std::to_string(g.trials.size()) + "," +
                (planner ? fixed(*planner, 3) : "") + "," + (frontier ? fixed(*frontier, 3) : "") + "\n";
    m.md_rows += "| " + g.world + " | " + g.method + " | " + std::to_string(g.trials.size()) + " | " + t.avg.show(1) +
                 " | " + t.max.show(1) + " | " + t.min.show(1) + " | " + d.avg.show(1) + " | " + d.max.show(1) +
                 " | " + d.min.show(1) + " | " + fixed(g.coverage_mean(), 4) + " | " + fixed(g.coverage_min(), 4) +
                 " | " + std::to_string(g.collisions()) + " | " + statuses_text(st) + " | " + opt(planner, 1) +
                 " | " + opt(frontier, 3) + " |\n";
  }
  return m;
}

std::string trials_csv(const std::vector<std::pair<TrialSummary, bool>>& rows) {
  std::string csv =
      "world,method,seed,status,exploration_time_s,distance_m,coverage,explored_volume_m3,"
      "collisions,sim_time_s,in_table\n";
  for (const auto& [s, in] : rows)
    csv += s.key.world + "," + s.key.method + "," + std::to_string(s.key.seed) + "," + s.status + "," +
           fixed(s.exploration_time_s, 3) + "," + fixed(s.distance_m, 3) + "," + fixed(s.coverage, 6) + "," +
           fixed(s.explored_volume_m3, 3) + "," + std::to_string(s.collisions) + "," + fixed(s.sim_time_s, 3) + "," +
           (in ? "1" : "0") + "\n";
  return csv;
}

std::string caps_text(Collected& c) {
  std::string text;
  for (const auto& w : c.worlds) {
    const auto& cap = c.caps[w];
    if (cap)
      text += "- " + w + ": methods other than oto capped at " + fixed(cap->cap_s, 1) + " s = " + fixed(c.factor, 2) +
              " × oto's longest exploration time " + fixed(cap->max_oto_time_s, 1) + " s (seed " +
              std::to_string(cap->max_seed) + ")\n";
    else if (c.oto_seeds[w].empty())
      text += "- " + w + ": no oto trials, no cap beyond the default\n";
    else
      text += "- " + w + ": cap unknown, " + std::to_string(c.oto_seeds[w].size()) + " of " +
              std::to_string(c.spec ? c.spec->trials : 0) + " oto trials finished\n";
  }
  return text;
}

std::string report_header(const Collected& c) {
  std::string md = "# Benchmark report\n\n";
  if (c.spec) {
    std::string ws, ms;
    for (const auto& w : c.spec->worlds) ws += (ws.empty() ? "" : ", ") + w;
    for (const auto& m : c.spec->methods) ms += (ms.empty() ? "" : ", ") + m;
    md += "Worlds " + ws + "; methods " + ms + "; " + std::to_string(c.spec->trials) + " trials each (seeds " +
          std::to_string(c.spec->seed_base) + "–" + std::to_string(c.spec->seed_base + c.spec->trials - 1) +
          "); cap factor " + fixed(c.factor, 2) + ". ";
  }
  return md + std::to_string(c.counts.trials) + " trials in the table.\n\n";
}

}  // namespace

ReportCounts write_report(const fs::path& out, const fs::path& paper_csv, const fs::path& oracle_from) {
  Collected c = collect(out, oracle_from);
  const auto [reach_rows, reach_csv] = coverage_times(c.groups);
  const MainTable table = main_table(c.groups, c.caps);
  const std::string oracle_text = against_oracle(c.groups);
  std::string md = report_header(c);
  md +=
      "## Results (in the form of the paper's Table II)\n\n"
      "Exploration time in s, movement distance in m. \">X\": at least X, because trials stopped "
      "at the "
      "time cap (status time_cap). Coverage at the end of the run. Planning: median over trials of "
      "each "
      "trial's median planning-cycle time; frontier update: the same for the frontier detection "
      "alone "
      "(wall clock, ms; also in timing.csv, never in table.csv).\n\n"
      "| world | method | trials | time avg | time max | time min | distance avg | distance max | "
      "distance min | "
      "coverage mean | coverage min | collisions | status | planning ms | frontier update ms |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n" +
      table.md_rows +
      "\n## Time to coverage\n\n"
      "When the simulator's ground-truth coverage first reached 0.90 and 0.95 (s; median over the "
      "trials that reached it, and how many did; also coverage_time.csv). Methods stop by their own "
      "rules at different coverage, so this compares them at equal coverage.\n\n"
      "| world | method | time to 0.90 | reached | time to 0.95 | reached |\n|---|---|---|---|---|---|\n" +
      reach_rows + "\n## Time caps\n\n" + caps_text(c);
  if (!c.left_out.empty())
    md +=
        "\n## Left out: ran past the cap (a shard without the cap); `oto_bench --resume` runs them "
        "again\n\n" +
        c.left_out;
  if (!c.missing.empty()) md += "\n## Not finished\n\n" + c.missing;
  if (!oracle_text.empty()) md += "\n## Against the oracle\n\n" + c.oracle_note + oracle_text;
  md += "\n## Against the paper\n\n" + comparison(c.groups, paper_csv);
  md += runlog_section(out);

  write_text_atomic(out / "table.csv", table.csv);
  write_text_atomic(out / "timing.csv", table.timing);
  write_text_atomic(out / "trials.csv", trials_csv(c.rows));
  write_text_atomic(out / "coverage_time.csv", reach_csv);
  write_text_atomic(out / "table.md", md);
  return c.counts;
}

void make_plots(const fs::path& out, const fs::path& repo, const fs::path& paper_csv, const fs::path& oracle_from) {
  const std::string python = "/usr/bin/python3";
  const fs::path script = repo / "scripts" / "plot_bench.py";
  if (::access(python.c_str(), X_OK) != 0) {
    std::printf("oto_bench: no plots (%s not found)\n", python.c_str());
    return;
  }
  std::error_code ec;
  fs::create_directories(out / "plots", ec);
  const fs::path log = out / "plots" / "plot.log";
  std::vector<std::string> argv = {python, script.string(), "--out", out.string(), "--paper", paper_csv.string()};
  if (!oracle_from.empty()) argv.insert(argv.end(), {"--oracle-from", oracle_from.string()});
  const int rc = run_logged(argv, log);
  if (rc == 0)
    std::printf("oto_bench: plots in %s\n", (out / "plots").string().c_str());
  else if (rc == 3)
    std::printf("oto_bench: no plots (matplotlib missing: apt-get install python3-matplotlib)\n");
  else
    std::printf("oto_bench: plotting failed (exit %d), see %s\n", rc, log.string().c_str());
}

}  // namespace oto::bench
