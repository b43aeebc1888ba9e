#pragma once
// An undirected graph of places on walkable ground joined by straight
// traversable drives: GBP's local roadmap (an RRG) and its global graph.
// Edge costs are lengths; shortest paths by Dijkstra with ties broken by
// vertex index, so that the same graph gives the same paths.

#include <Eigen/Core>
#include <vector>

#include "oto/perception/traversability.hpp"

namespace oto::planners::gbp {

class GroundGraph {
 public:
  struct Vertex {
    size_t cell = 0;         // traversable floor cell
    Eigen::Vector3d base_W;  // vehicle base on it
  };
  struct Edge {
    int to = -1;
    double length_m = 0.0;
  };
  // Shortest paths from one vertex: distances (inf where unreachable) and
  // the tree of predecessors (-1 at the source and where unreachable).
  struct ShortestPaths {
    int source = -1;
    std::vector<double> distance_m;
    std::vector<int> parent;
    // Vertices from the source to v; empty if v is unreachable.
    std::vector<int> path_to(int v) const;
  };

  int add_vertex(size_t cell, const Eigen::Vector3d& base_W);
  // Adds the edge a-b (length: the distance between the bases) unless it exists.
  void add_edge(int a, int b);
  bool has_edge(int a, int b) const;
  // Drops the edge a-b if it exists (the map showed it blocked).
  void remove_edge(int a, int b);

  int size() const { return static_cast<int>(vertices_.size()); }
  const Vertex& vertex(int v) const { return vertices_[v]; }
  const std::vector<Edge>& edges(int v) const { return edges_[v]; }
  size_t num_edges() const { return num_edges_; }

  // Nearest vertex to p_W (3D), -1 if the graph is empty; ties: lower index.
  int nearest(const Eigen::Vector3d& p_W) const;
  // Vertices within radius_m of p_W (3D), by index.
  std::vector<int> within(const Eigen::Vector3d& p_W, double radius_m) const;
  ShortestPaths shortest_paths(int source) const;

 private:
  std::vector<Vertex> vertices_;
  std::vector<std::vector<Edge>> edges_;
  size_t num_edges_ = 0;
};

// RRG connection: joins v to every other vertex within radius_m that the
// vehicle can drive to in a straight line (edge_traversable). Returns the
// number of edges added.
int connect_within(GroundGraph& graph, int v, const perception::TraversabilityMap& trav, double radius_m);

}  // namespace oto::planners::gbp
