#include "bench_runlog.hpp"

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

#include "bench_common.hpp"
#include "oto/apps/build_info.hpp"
#include "oto/apps/provenance.hpp"

namespace oto::bench {

namespace {

// First line of a command's stdout ("" if it fails).
std::string first_line_of(const std::string& command) {
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return "";
  char buf[512];
  std::string line;
  if (std::fgets(buf, sizeof(buf), p)) line = buf;
  const int rc = ::pclose(p);
  if (rc != 0) return "";
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

void append(const fs::path& out, const std::string& text) {
  std::ofstream log(runlog_file(out), std::ios::app | std::ios::binary);
  log << text;
  log.flush();
  if (!log) throw InputError(runlog_file(out).string() + ": cannot write");
}

}  // namespace

std::string repository_commit(const fs::path& repo) {
  const std::string git = "git -C " + shell_quoted(repo.string()) + " ";
  const std::string head = first_line_of(git + "rev-parse HEAD 2>/dev/null");
  if (head.empty()) return "unknown";
  const std::string dirty =
      first_line_of(git + "status --porcelain --untracked-files=no 2>/dev/null");
  return dirty.empty() ? head : head + " (with local changes)";
}

fs::path runlog_file(const fs::path& out) { return out / "runs.md"; }

void append_run_start(const fs::path& out, const apps::MachineInfo& m, const std::string& commit,
                      const std::string& command_line, const fs::path& profiles) {
  std::string t = "\n## Run started " + utc_now() + "\n\n";
  t += "- command: `" + command_line + "`\n";
  t += "- repository commit: " + commit + "\n";
  t += "- planner profiles from: " + profiles.string() + "\n";
  t += "- program: " + apps::version_line("oto_bench") + "; bench folder format " +
       std::to_string(apps::kBenchFormatVersion) + "\n";
  t += "- host: " + m.host + "; " + m.os + "; " + m.kernel + "\n";
  t += "- CPU: " + m.cpu + ", " + std::to_string(m.cores) + " logical cores; memory " +
       fixed(m.memory_gib, 1) + " GiB\n";
  if (!m.compiler.empty()) t += "- oto_bench compiled by " + m.compiler + "\n";
  append(out, t);
}

void append_run_end(const fs::path& out, double wall_s, int exit_code) {
  const char* how = exit_code == 0    ? "every trial finished"
                    : exit_code == 1   ? "some trials failed"
                    : exit_code >= 128 ? "interrupted"
                                       : "refused to start";
  append(out, "- ended " + utc_now() + " (" + how + ", exit " + std::to_string(exit_code) +
                  "), wall " + fixed(wall_s, 1) + " s\n");
}

std::string runlog_section(const fs::path& out) {
  std::error_code ec;
  if (!fs::exists(runlog_file(out), ec)) return "";
  // The log's headings (# merged, ## run) nest under the report's section.
  std::string text, line;
  std::istringstream in(read_text(runlog_file(out)));
  while (std::getline(in, line)) text += (line.rfind("#", 0) == 0 ? "##" + line : line) + "\n";
  return "\n## Machines and code (runs.md)\n" + text;
}

void merge_runlogs(const fs::path& out, const std::vector<fs::path>& shards) {
  std::string merged;
  for (const auto& dir : shards) {
    std::error_code ec;
    if (!fs::exists(runlog_file(dir), ec)) continue;
    merged += "\n# Shard " + dir.string() + "\n" + read_text(runlog_file(dir));
  }
  if (!merged.empty())
    append(out, "\n# Merged " + utc_now() + " from " + std::to_string(shards.size()) +
                    " folders\n" + merged);
}

}  // namespace oto::bench
