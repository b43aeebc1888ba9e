#pragma once
// Roadmap of visited poses: nodes where the robot has been (every
// spacing_m of travel), edges along its trajectory and between nearby nodes
// with a clear traversable straight line. Global routes between distant
// subspaces are priced on it (TARE's keypose graph).

#include <Eigen/Core>
#include <vector>

#include "oto/perception/traversability.hpp"

namespace oto::perception {

class Roadmap {
 public:
  struct Config {
    double spacing_m = 1.5;
    double connect_radius_m = 4.0;
  };
  explicit Roadmap(const Config& config) : config_(config) {}

  // Adds the robot's pose if it moved far enough from the last node.
  void add_pose(const Eigen::Vector3d& base_W, const TraversabilityMap& trav);
  size_t size() const { return nodes_.size(); }
  const Eigen::Vector3d& node(size_t i) const { return nodes_[i]; }
  // Nearest node to p (Euclidean, prefers the same level), or -1 if empty.
  int nearest(const Eigen::Vector3d& p_W) const;
  // Shortest roadmap distances from node `source` to all nodes (inf if
  // unreachable). Given `targets`, the search stops once all of theirs are
  // final: only those entries are then exact, the rest upper bounds.
  std::vector<double> distances_from(int source, const std::vector<int>& targets = {}) const;

 private:
  struct Edge {
    int to;
    double cost;
  };
  Config config_;
  std::vector<Eigen::Vector3d> nodes_;
  std::vector<std::vector<Edge>> edges_;
};

// True if the straight segment between two floor positions runs over
// traversable cells only (sampled every half cell), each with at least
// min_clearance_m to obstacles (0: any traversable cell).
bool straight_traversable(const TraversabilityMap& trav, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                          double min_clearance_m = 0.0);

}  // namespace oto::perception
