#include "bench_runlog.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>

#include "bench_common.hpp"

namespace oto::bench {

namespace {

// The value of the first "key: value" (or key=value) line starting with key.
std::string field(const fs::path& file, const std::string& key, char sep) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) != 0) continue;
    const size_t at = line.find(sep);
    if (at == std::string::npos) continue;
    std::string v = line.substr(at + 1);
    const size_t b = v.find_first_not_of(" \t\"");
    const size_t e = v.find_last_not_of(" \t\"");
    return b == std::string::npos ? "" : v.substr(b, e - b + 1);
  }
  return "";
}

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

MachineInfo this_machine() {
  MachineInfo m;
  char host[256] = {};
  if (::gethostname(host, sizeof(host) - 1) == 0) m.host = host;
  m.cpu = field("/proc/cpuinfo", "model name", ':');
  m.cores = std::thread::hardware_concurrency();
  const std::string mem_kb = field("/proc/meminfo", "MemTotal", ':');
  if (!mem_kb.empty()) m.memory_gib = std::stod(mem_kb) / (1024.0 * 1024.0);
  m.os = field("/etc/os-release", "PRETTY_NAME", '=');
  utsname u{};
  if (::uname(&u) == 0) m.kernel = std::string(u.sysname) + " " + u.release + " " + u.machine;
#if defined(__clang__)
  m.compiler = "oto_bench compiled by clang " __VERSION__;
#elif defined(__GNUC__)
  m.compiler = "oto_bench compiled by GCC " __VERSION__;
#endif
  return m;
}

std::string repository_commit(const fs::path& repo) {
  const std::string git = "git -C " + shell_quoted(repo.string()) + " ";
  const std::string head = first_line_of(git + "rev-parse HEAD 2>/dev/null");
  if (head.empty()) return "unknown";
  const std::string dirty =
      first_line_of(git + "status --porcelain --untracked-files=no 2>/dev/null");
  return dirty.empty() ? head : head + " (with local changes)";
}

fs::path runlog_file(const fs::path& out) { return out / "runs.md"; }

void append_run_start(const fs::path& out, const MachineInfo& m, const std::string& commit,
                      const std::string& command_line) {
  std::string t = "\n## Run started " + utc_now() + "\n\n";
  t += "- command: `" + command_line + "`\n";
  t += "- repository commit: " + commit + "\n";
  t += "- host: " + m.host + "; " + m.os + "; " + m.kernel + "\n";
  t += "- CPU: " + m.cpu + ", " + std::to_string(m.cores) + " logical cores; memory " +
       fixed(m.memory_gib, 1) + " GiB\n";
  if (!m.compiler.empty()) t += "- " + m.compiler + "\n";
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
