#include "oto/planners/tare/subspaces.hpp"

#include <cmath>
#include <stdexcept>

namespace oto::planners::tare {

void Subspaces::Config::validate() const {
  if (!(cell_size_m > 0.0)) throw std::invalid_argument("cell_size_m: must be > 0");
  if (!(cell_height_m > 0.0)) throw std::invalid_argument("cell_height_m: must be > 0");
  if (!(min_gain > 0.0)) throw std::invalid_argument("min_gain: must be > 0");
  if (!(reached_radius_m > 0.0)) throw std::invalid_argument("reached_radius_m: must be > 0");
}

Subspaces::Subspaces(const Eigen::AlignedBox3d& bounds_W, const Config& config)
    : config_(config), bounds_W_(bounds_W) {
  config_.validate();
  const Eigen::Vector3d size = bounds_W.sizes();
  dims_ = Eigen::Vector3i(static_cast<int>(std::ceil(size.x() / config_.cell_size_m)),
                          static_cast<int>(std::ceil(size.y() / config_.cell_size_m)),
                          static_cast<int>(std::ceil(size.z() / config_.cell_height_m)));
  dims_ = dims_.cwiseMax(1);
  const size_t n = static_cast<size_t>(dims_.prod());
  state_.assign(n, SubspaceState::kUnseen);
  goal_.assign(n, std::nullopt);
  goal_gain_.assign(n, 0.0);
  unreachable_.assign(n, 0);
  given_up_at_W_.assign(n, {});
}

std::optional<size_t> Subspaces::cell_of(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d rel = p_W - bounds_W_.min();
  const int x = static_cast<int>(std::floor(rel.x() / config_.cell_size_m));
  const int y = static_cast<int>(std::floor(rel.y() / config_.cell_size_m));
  const int z = static_cast<int>(std::floor(rel.z() / config_.cell_height_m));
  if (x < 0 || y < 0 || z < 0 || x >= dims_.x() || y >= dims_.y() || z >= dims_.z()) return std::nullopt;
  return static_cast<size_t>((z * dims_.y() + y) * dims_.x() + x);
}

Eigen::Vector3d Subspaces::centre_W(size_t cell) const {
  const int i = static_cast<int>(cell);
  const int x = i % dims_.x(), y = (i / dims_.x()) % dims_.y(), z = i / (dims_.x() * dims_.y());
  return bounds_W_.min() + Eigen::Vector3d((x + 0.5) * config_.cell_size_m, (y + 0.5) * config_.cell_size_m,
                                           (z + 0.5) * config_.cell_height_m);
}

void Subspaces::update_from_local(const LocalViewpoints& local, double inner_margin_m) {
  Eigen::AlignedBox3d inner = local.horizon_W;
  inner.min().head<2>().array() += inner_margin_m;
  inner.max().head<2>().array() -= inner_margin_m;
  // Judge the cells whose centre (in xy, on the robot's level) lies inside.
  std::vector<char> judged(state_.size(), 0);
  for (size_t c = 0; c < state_.size(); ++c) {
    const Eigen::Vector3d centre = centre_W(c);
    const Eigen::Vector3d probe(centre.x(), centre.y(), local.horizon_W.center().z());
    if (!inner.contains(probe) || cell_of(probe) != c) continue;
    judged[c] = 1;
    state_[c] = SubspaceState::kCovered;
    goal_[c].reset();
    goal_gain_[c] = 0.0;
  }
  for (const Viewpoint& v : local.viewpoints) {
    const auto c = cell_of(v.base_W);
    if (!c || !judged[*c] || v.gain < config_.min_gain || given_up_near(*c, v.base_W)) continue;
    state_[*c] = SubspaceState::kExploring;
    unreachable_[*c] = 0;
    if (v.gain > goal_gain_[*c]) {
      goal_gain_[*c] = v.gain;
      goal_[*c] = v.floor_cell;
    }
  }
}

void Subspaces::update_from_frontiers(const std::vector<perception::FrontierCluster>& open_clusters,
                                      const perception::TraversabilityMap& trav, size_t reopen_margin_cells) {
  // Frontiers more than 2 m above any floor nearby are out of a ground
  // robot's reach (the tops of walls): they give no goal and count for nothing.
  struct Reachable {
    size_t cell, floor, size;
  };
  std::vector<Reachable> reachable;
  std::vector<size_t> open_cells(state_.size(), 0);
  for (const perception::FrontierCluster& f : open_clusters) {
    const auto c = cell_of(f.lowest_W);
    if (!c) continue;
    auto floor = trav.floor_near(f.lowest_W, 2.0, 6.0);
    // The nearest floor may be an island at the ground's own level: floor
    // seen through an opening whose near side no ray has reached (the lowest
    // ring meets the floor 2.8 m out). The ground round it, within a cell of
    // its level, is where the frontier is explored from; the top of a box
    // or a wall has none.
    if (floor && !trav.on_ground_of_size(*floor, kMinGroundCells)) {
      const double res = trav.map().resolution_m();
      floor = trav.floor_near(trav.base_W(*floor) + Eigen::Vector3d(0, 0, res), 2.0 * res, 6.0,
                              [&](size_t cell) { return trav.on_ground_of_size(cell, kMinGroundCells); });
    }
    if (!floor || given_up_near(*c, trav.base_W(*floor))) continue;
    reachable.push_back({*c, *floor, f.cells.size()});
    open_cells[*c] += f.cells.size();
  }
  for (const Reachable& r : reachable) {
    if (state_[r.cell] == SubspaceState::kExploring) continue;
    if (state_[r.cell] == SubspaceState::kCovered && open_cells[r.cell] <= reopen_margin_cells) continue;
    state_[r.cell] = SubspaceState::kExploring;
    goal_[r.cell] = r.floor;  // the largest cluster's (clusters come largest first)
    goal_gain_[r.cell] = 0.0;
  }
}

std::optional<size_t> Subspaces::refresh_goal(size_t cell, const perception::TraversabilityMap& trav) {
  std::optional<size_t>& goal = goal_[cell];
  if (!goal || trav.is_traversable(*goal)) return goal;
  // From half a metre above: the refined floor may lie a cell higher.
  if (const auto moved = trav.floor_near(trav.base_W(*goal) + Eigen::Vector3d(0, 0, 0.5), 1.0, 1.0)) goal = moved;
  return goal;
}

void Subspaces::accept_as_covered(size_t cell, const Eigen::Vector3d& robot_W) {
  state_[cell] = SubspaceState::kCovered;
  goal_[cell].reset();
  goal_gain_[cell] = 0.0;
  if (!given_up_near(cell, robot_W)) given_up_at_W_[cell].push_back(robot_W);
}

bool Subspaces::given_up_near(size_t cell, const Eigen::Vector3d& p_W) const {
  const double r2 = config_.reached_radius_m * config_.reached_radius_m;
  for (const Eigen::Vector3d& q : given_up_at_W_[cell])
    if ((q - p_W).squaredNorm() <= r2) return true;
  return false;
}

std::vector<size_t> Subspaces::exploring() const {
  std::vector<size_t> out;
  for (size_t c = 0; c < state_.size(); ++c)
    if (state_[c] == SubspaceState::kExploring && goal_[c] && !unreachable_[c]) out.push_back(c);
  return out;
}

}  // namespace oto::planners::tare

namespace oto::planners::tare {

size_t Subspaces::num_unreachable() const {
  size_t n = 0;
  for (size_t c = 0; c < state_.size(); ++c) n += state_[c] == SubspaceState::kExploring && unreachable_[c];
  return n;
}

}  // namespace oto::planners::tare
