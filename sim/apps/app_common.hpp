#pragma once
// Small helpers shared by the command-line programs.

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace oto::apps {

// Bad command-line use: one line on stderr, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline std::filesystem::path default_cache_dir() {
  if (const char* dir = std::getenv("OTO_CACHE_DIR")) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME")) return std::filesystem::path(xdg) / "oto_explore";
  if (const char* home = std::getenv("HOME")) return std::filesystem::path(home) / ".cache" / "oto_explore";
  return {};
}

inline uint64_t parse_seed(const std::string& text) {
  size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || text[0] == '-')
    throw UsageError("--seed: expected a non-negative integer, got '" + text + "'");
  return v;
}

}  // namespace oto::apps
