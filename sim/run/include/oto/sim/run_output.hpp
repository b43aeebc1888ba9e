#pragma once
// Writes one run's files (metrics.csv, trajectory.csv, summary.json, PNG
// renders) into a staging folder and moves it into place only when complete,
// so an interrupted or failed run never leaves half-written results.

#include <filesystem>
#include <string>

#include "oto/json/writer.hpp"
#include "oto/sim/simulation.hpp"

namespace oto::sim {

struct RunIdentity {
  std::string world;
  std::string method;
  uint64_t seed = 0;
};

// Summary keys fixed by the simulator (later work adds keys, never renames).
json::Object make_summary(const RunIdentity& id, const RunResult& result);

class RunOutput {
 public:
  // Throws InputError (naming out_dir) unless out_dir is free: absent, or,
  // with replace, the folder of an earlier run (it holds summary.json,
  // metrics.csv and trajectory.csv). A file, or a folder of anything else,
  // is never replaced.
  static void check_target(const std::filesystem::path& out_dir, bool replace);
  // Checks out_dir, then creates the staging folder beside it. Throws
  // InputError if out_dir is not free or its parent cannot be written.
  explicit RunOutput(std::filesystem::path out_dir, bool replace = false);
  ~RunOutput();  // removes the staging folder unless commit() succeeded
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  void write_metrics(const RunResult& result) const;
  void write_trajectory(const RunResult& result) const;
  // collisions.csv (t, x, y, z of each contact), only if there were any.
  void write_collisions(const RunResult& result) const;
  void write_text(const std::string& name, const std::string& text) const;
  // Moves the staging folder to out_dir, replacing an earlier run there
  // (checked again: the folder may have changed while the run went on).
  void commit();

 private:
  std::filesystem::path out_dir_;
  std::filesystem::path staging_;
  bool replace_ = false;
  bool committed_ = false;
};

}  // namespace oto::sim
