#pragma once
// Distances between viewpoints over the graph of the local lattice (TARE
// prices its local tours the same way): lattice neighbours are joined when
// the straight segment between them is traversable, and a Dijkstra from a
// viewpoint over a few thousand nodes gives its distance to all others. This
// replaces one grid A* per viewpoint pair, which in a maze costs hundreds of
// searches per planning cycle.

#include <unordered_map>
#include <vector>

#include "oto/perception/traversability.hpp"
#include "oto/planners/tare/viewpoints.hpp"

namespace oto::planners::tare {

class ViewpointGraph {
 public:
  ViewpointGraph(const LocalViewpoints& local, const perception::TraversabilityMap& trav);

  // Shortest distance between two lattice nodes over the graph, or +inf when
  // the coarse graph does not connect them (a door narrower than the lattice
  // spacing can split it: callers then fall back to a grid search).
  double distance_m(int from_node, int to_node) const;
  size_t num_edges() const { return num_edges_; }

 private:
  struct Edge {
    int to;
    double cost;
  };
  const std::vector<double>& field(int source) const;

  std::vector<std::vector<Edge>> edges_;
  size_t num_edges_ = 0;
  mutable std::unordered_map<int, std::vector<double>> fields_;  // per source node, computed on demand
};

}  // namespace oto::planners::tare
