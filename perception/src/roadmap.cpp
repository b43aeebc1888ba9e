#include "oto/perception/roadmap.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace oto::perception {

bool straight_traversable(const TraversabilityMap& trav, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                          double min_clearance_m) {
  const double res = trav.map().resolution_m();
  const double len = (b_W - a_W).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * res))));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector3d p = a_W + (b_W - a_W) * (static_cast<double>(i) / steps);
    const auto cell = trav.floor_under(p);
    if (!cell || trav.clearance_m(*cell) < min_clearance_m) return false;
  }
  return true;
}

void Roadmap::add_pose(const Eigen::Vector3d& base_W, const TraversabilityMap& trav) {
  if (!nodes_.empty() && (nodes_.back() - base_W).norm() < config_.spacing_m) return;
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(base_W);
  edges_.emplace_back();
  if (id > 0) {  // the trajectory itself is a valid route
    const double c = (nodes_[id - 1] - base_W).norm();
    edges_[id - 1].push_back({id, c});
    edges_[id].push_back({id - 1, c});
  }
  for (int j = 0; j + 1 < id; ++j) {
    const double c = (nodes_[j] - base_W).norm();
    if (c > config_.connect_radius_m || !straight_traversable(trav, nodes_[j], base_W)) continue;
    edges_[j].push_back({id, c});
    edges_[id].push_back({j, c});
  }
}

int Roadmap::nearest(const Eigen::Vector3d& p_W) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const Eigen::Vector3d d = nodes_[i] - p_W;
    const double cost = d.head<2>().squaredNorm() + 25.0 * d.z() * d.z();  // other levels are far
    if (cost < best_d) {
      best_d = cost;
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::vector<double> Roadmap::distances_from(int source, const std::vector<int>& targets) const {
  std::vector<double> dist(nodes_.size(), std::numeric_limits<double>::infinity());
  if (source < 0) return dist;
  std::vector<char> wanted;  // targets whose distance is not final yet
  size_t left = 0;
  if (!targets.empty()) {
    wanted.assign(nodes_.size(), 0);
    for (int t : targets)
      if (t >= 0 && static_cast<size_t>(t) < nodes_.size() && !wanted[t]) {
        wanted[t] = 1;
        ++left;
      }
  }
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    // A node leaves the queue at its final distance (entries are pushed on
    // strict improvement only, so this happens once per node).
    if (!wanted.empty() && wanted[u]) {
      wanted[u] = 0;
      if (--left == 0) break;
    }
    for (const Edge& e : edges_[u])
      if (d + e.cost < dist[e.to]) {
        dist[e.to] = d + e.cost;
        open.push({dist[e.to], e.to});
      }
  }
  return dist;
}

}  // namespace oto::perception
