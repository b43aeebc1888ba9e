#pragma once
// Which machine and which code a bench ran on. Every oto_bench run appends
// an entry to DIR/runs.md when it starts (host, CPU, cores, memory, OS,
// compiler, the repository's commit, the command) and a line when it ends
// (wall time, exit code), so a bench resumed on another day or
// host keeps the record of each part. Append-only: nothing written is lost.
// merge joins the shards' logs into the merged folder's runs.md.

#include <filesystem>
#include <string>
#include <vector>

#include "oto/apps/machine.hpp"

namespace oto::bench {

namespace fs = std::filesystem;

// "COMMIT" or "COMMIT (with local changes)"; "unknown" outside a git checkout.
std::string repository_commit(const fs::path& repo);

fs::path runlog_file(const fs::path& out);

void append_run_start(const fs::path& out, const apps::MachineInfo& machine, const std::string& commit,
                      const std::string& command_line, const fs::path& profiles);
void append_run_end(const fs::path& out, double wall_s, int exit_code);

// The log as a section of table.md ("" if there is none).
std::string runlog_section(const fs::path& out);

// merge: the shards' logs, each under a heading naming its folder.
void merge_runlogs(const fs::path& out, const std::vector<fs::path>& shards);

}  // namespace oto::bench
