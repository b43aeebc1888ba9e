#pragma once
// What made a run folder or a bench folder, so that it still says so years
// later: the formats' versions, the build (version, commit, uncommitted
// changes, libraries), the machine, and the files' SHA-256 hashes.
//
// A run folder's run.json holds it (format 2; folders without run.json are
// format 1); a bench folder's bench.json carries kBenchFormatVersion and its
// runs.md each run's build and machine. Readers accept every format up to
// their own and refuse newer ones with one line.

#include <filesystem>
#include <string>

#include "oto/apps/machine.hpp"
#include "oto/json/writer.hpp"

namespace oto::apps {

inline constexpr int kRunFormatVersion = 2;
inline constexpr int kBenchFormatVersion = 2;

// The SHA-256 of a file's bytes as 64 hex digits (what sha256sum prints).
// Throws std::runtime_error naming the file if it cannot be read.
std::string file_sha256(const std::filesystem::path& file);

// {"version", "commit", "uncommitted_changes", "libraries": {name: version}}
json::Object build_json();
// {"host", "cpu", "cores", "memory_gib", "os", "kernel", "compiler"}
json::Object machine_json(const MachineInfo& machine);

}  // namespace oto::apps
