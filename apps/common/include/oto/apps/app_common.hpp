#pragma once
// Small helpers shared by the command-line programs.

#include <cstdio>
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

// Runs a program body and maps errors to the exit codes of all our programs:
// 2 with one line for bad use or bad input, 1 for internal errors.
template <class InputError, class Body>
int guarded_main(const char* program, Body&& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s (%s --help shows the usage)\n", program, e.what(), program);
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace oto::apps
