#pragma once
// What this program was built from: the project's version, the commit, whether
// the tree had uncommitted changes, and the libraries it was compiled against.
// Every run folder records it (run.json) and --version prints it.

#include <string>
#include <utility>
#include <vector>

namespace oto::apps {

struct BuildInfo {
  std::string version;
  std::string commit;  // "unknown" outside a git checkout
  bool dirty = false;  // tracked files differed from the commit at build time
  std::vector<std::pair<std::string, std::string>> libraries;  // name, version
};

const BuildInfo& build_info();

// "oto_explore 0.1.0 (commit 1a2b3c4d5e6f, modified tree)"
std::string version_line(const std::string& program);

}  // namespace oto::apps
