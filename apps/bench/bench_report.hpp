#pragma once
// The report of a bench folder, made from its finished trials alone (so
// `oto_bench report` can remake it at any time):
//   table.csv   per world and method, in the form of the paper's Table II
//               (exploration time and movement distance avg/max/min) plus
//               coverage mean/min, collisions and status counts; only values
//               that do not depend on the wall clock, so the same trials give
//               the same bytes
//   timing.csv  per world and method: median over trials of the planning
//               cycle median and of the frontier-update median (wall clock)
//   trials.csv  one row per trial (what the tables and plots used)
//   table.md    both tables, the caps, trials left out, and the paper's
//               Table II beside ours with the OTO/TARE ratios
// Trials of other methods that ran past their world's cap (a shard run
// without the cap) are left out and listed; they need a --resume.

#include <filesystem>
#include <string>

namespace oto::bench {

struct ReportCounts {
  size_t trials = 0;    // in the tables
  size_t past_cap = 0;  // finished but left out
  size_t missing = 0;   // of the manifest's trials, not finished
};

// paper_csv: the paper's Table II (results/paper_table2.csv); if absent the
// comparison block says so. oracle_from (optional): another bench folder
// whose oracle trials join the tables for the worlds `out` has none of. The
// oracle's route and drive do not depend on the seed (only the sensor noise
// does), so one oracle trial per world, run once, serves every bench.
ReportCounts write_report(const std::filesystem::path& out, const std::filesystem::path& paper_csv,
                          const std::filesystem::path& oracle_from = {});

// Runs scripts/plot_bench.py under /usr/bin/python3 into out/plots/; prints
// a one-line note (and carries on) if python3 or matplotlib is missing or the
// script fails.
void make_plots(const std::filesystem::path& out, const std::filesystem::path& repo,
                const std::filesystem::path& paper_csv, const std::filesystem::path& oracle_from = {});

}  // namespace oto::bench
