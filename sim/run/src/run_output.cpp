#include "oto/sim/run_output.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "oto/sim/errors.hpp"

namespace oto::sim {

namespace fs = std::filesystem;

json::Object make_summary(const RunIdentity& id, const RunResult& r) {
  json::Object j;
  j.add("world", id.world)
      .add("method", id.method)
      .add("seed", id.seed)
      .add("status", to_string(r.status))
      .add("exploration_time_s", r.exploration_time_s, 3)
      .add("distance_m", r.distance_m, 3)
      .add("coverage", r.coverage, 6)
      .add("explored_volume_m3", r.explored_volume_m3, 3)
      .add("collisions", r.collisions)
      .add("sim_time_s", r.sim_time_s, 3)
      .add("wall_time_s", r.wall_time_s, 3)
      .add("refused_steps", r.refused_steps)
      .add("scans", static_cast<uint64_t>(r.scans))
      .add("planner_calls", static_cast<uint64_t>(r.planner_calls));
  return j;
}

void RunOutput::check_target(const fs::path& out_dir, bool replace) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(out_dir, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(st)) throw InputError(out_dir.string(), "", "exists and is not a folder; not replaced");
  const bool earlier_run = fs::is_regular_file(out_dir / "summary.json") && fs::is_regular_file(out_dir / "metrics.csv") &&
                           fs::is_regular_file(out_dir / "trajectory.csv");
  if (!earlier_run)
    throw InputError(out_dir.string(), "", "exists and is not the folder of an earlier run; not replaced");
  if (!replace) throw InputError(out_dir.string(), "", "holds an earlier run; pass --replace to replace it");
}

RunOutput::RunOutput(fs::path out_dir, bool replace) : out_dir_(std::move(out_dir)), replace_(replace) {
  check_target(out_dir_, replace_);
  std::error_code ec;
  const fs::path parent = fs::absolute(out_dir_).parent_path();
  fs::create_directories(parent, ec);
  staging_ = parent / (out_dir_.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw InputError(out_dir_.string(), "", "cannot create output folder: " + ec.message());
}

RunOutput::~RunOutput() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void RunOutput::write_text(const std::string& name, const std::string& text) const {
  const fs::path file = staging_ / name;
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

void RunOutput::write_metrics(const RunResult& r) const {
  std::string text = "time_s,distance_m,explored_volume_m3,coverage,planner_ms\n";
  char line[160];
  for (const auto& m : r.metrics) {
    std::snprintf(line, sizeof(line), "%.3f,%.3f,%.3f,%.6f,%.3f\n", m.time_s, m.distance_m,
                  m.explored_volume_m3, m.coverage, m.planner_ms);
    text += line;
  }
  write_text("metrics.csv", text);
}

void RunOutput::write_collisions(const RunResult& r) const {
  if (r.collision_events.empty()) return;
  std::string text = "t,x,y,z\n";
  char line[128];
  for (const auto& c : r.collision_events) {
    std::snprintf(line, sizeof(line), "%.3f,%.4f,%.4f,%.4f\n", c.t_s, c.position_W.x(), c.position_W.y(),
                  c.position_W.z());
    text += line;
  }
  write_text("collisions.csv", text);
}

void RunOutput::write_trajectory(const RunResult& r) const {
  std::string text = "t,x,y,z,yaw\n";
  char line[160];
  for (size_t i = 0; i < r.trajectory.size(); ++i) {
    const auto& s = r.trajectory[i];
    std::snprintf(line, sizeof(line), "%.3f,%.4f,%.4f,%.4f,%.5f\n", s.t_s, s.position_W.x(),
                  s.position_W.y(), s.position_W.z(), r.trajectory_yaw_rad[i]);
    text += line;
  }
  write_text("trajectory.csv", text);
}

void RunOutput::commit() {
  check_target(out_dir_, replace_);
  std::error_code ec;
  if (fs::exists(out_dir_)) {
    // Move the old results aside first so a failure never leaves neither.
    const fs::path old = staging_.string() + ".old";
    fs::rename(out_dir_, old, ec);
    if (ec) throw std::runtime_error(out_dir_.string() + ": cannot replace: " + ec.message());
    fs::rename(staging_, out_dir_);
    fs::remove_all(old, ec);
  } else {
    fs::rename(staging_, out_dir_);
  }
  committed_ = true;
}

}  // namespace oto::sim
