#include "oto/apps/machine.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <thread>

namespace oto::apps {

namespace {

// The value of the first "key: value" (or key=value) line starting with key.
std::string field(const std::string& file, const std::string& key, char sep) {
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
  m.compiler = "clang " __VERSION__;
#elif defined(__GNUC__)
  m.compiler = "GCC " __VERSION__;
#endif
  return m;
}

}  // namespace oto::apps
