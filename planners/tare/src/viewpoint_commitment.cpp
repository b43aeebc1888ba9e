#include "oto/planners/tare/viewpoint_commitment.hpp"

#include <algorithm>
#include <stdexcept>

namespace oto::planners::tare {

void ViewpointCommitment::Config::validate() const {
  if (!(hold_s > 0.0)) throw std::invalid_argument("commitment.hold_s must be > 0");
  if (!(reached_radius_m > 0.0))
    throw std::invalid_argument("commitment.reached_radius_m must be > 0");
}

ViewpointCommitment::ViewpointCommitment() : ViewpointCommitment(Config{}) {}

ViewpointCommitment::ViewpointCommitment(const Config& config) : config_(config) {
  config_.validate();
}

namespace {

void append_target_cells(const LocalViewpoints& local, const Viewpoint& v,
                         std::vector<size_t>& cells) {
  for (int t : v.targets)
    cells.insert(cells.end(), local.targets[t].cells.begin(), local.targets[t].cells.end());
}

}  // namespace

bool ViewpointCommitment::reached_along(const Eigen::Vector3d& goal_base_W,
                                        const std::vector<Eigen::Vector3d>& track_W) const {
  for (size_t k = 0; k < track_W.size(); ++k) {
    if (reached(goal_base_W, track_W[k])) return true;
    if (k == 0) continue;
    const Eigen::Vector3d ab = track_W[k] - track_W[k - 1];
    const double len_sq = ab.squaredNorm();
    if (len_sq == 0.0) continue;
    const double t = std::clamp((goal_base_W - track_W[k - 1]).dot(ab) / len_sq, 0.0, 1.0);
    if (reached(goal_base_W, track_W[k - 1] + t * ab)) return true;
  }
  return false;
}

void ViewpointCommitment::commit(const LocalViewpoints& local, int viewpoint, double t_s) {
  if (viewpoint < 0 || static_cast<size_t>(viewpoint) >= local.viewpoints.size())
    throw std::out_of_range("ViewpointCommitment::commit: no such viewpoint");
  const Viewpoint& v = local.viewpoints[viewpoint];
  goal_ = v.floor_cell;
  since_s_ = t_s;
  promised_cells_.clear();
  append_target_cells(local, v, promised_cells_);
}

std::vector<size_t> ViewpointCommitment::arrive(const LocalViewpoints& local) {
  std::vector<size_t> cells;
  if (!goal_) return cells;
  cells.swap(promised_cells_);
  for (const Viewpoint& v : local.viewpoints)
    if (v.floor_cell == *goal_) append_target_cells(local, v, cells);
  reset();
  return cells;
}

void ViewpointCommitment::reset() {
  goal_.reset();
  since_s_ = 0.0;
  promised_cells_.clear();
}

}  // namespace oto::planners::tare
