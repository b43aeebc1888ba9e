#pragma once
// The reachable ground as a graph: cells of the walkable surface the vehicle
// can reach from the start (flood fill over 8-connected cells; at each cell
// centre the vehicle stands by its own rule, Terrain::place), with their 8-neighbour
// adjacency, the view poses the ground truth scans from, and the searches the
// known-map oracle runs on it. Simulator side: built from the TRUE mesh.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "oto/sim/terrain.hpp"

namespace oto::sim {

struct ReachableGround {
  double cell_m = 0.25;
  Eigen::Vector2d origin_W{0, 0};  // corner of cell (0, 0): the exploration bounds' minimum
  int nx = 0, ny = 0;              // cells per axis over the bounds
  // Cell centres on the walkable surface, in breadth-first order from the
  // start's cell (node 0). This order is what the ground truth stores.
  std::vector<Eigen::Vector3f> nodes_W;
  std::vector<std::array<int, 2>> cell_of_node;  // (ix, iy) of each node
  // Symmetric adjacency in compressed rows: the neighbours of node i are
  // neighbours[neighbour_begin[i] .. neighbour_begin[i + 1]), ascending.
  std::vector<uint32_t> neighbour_begin;
  std::vector<int> neighbours;
  // Nodes per cell (several on multi-level worlds), same layout per cell.
  std::vector<uint32_t> column_begin;
  std::vector<int> column_nodes;

  size_t size() const { return nodes_W.size(); }
  std::span<const int> neighbours_of(int node) const {
    return {neighbours.data() + neighbour_begin[node],
            neighbours.data() + neighbour_begin[node + 1]};
  }
  std::span<const int> nodes_in_cell(int ix, int iy) const;  // empty outside the grid
  // The node in the cell under p_W whose surface is closest to p_W.z(), if
  // within max_dz_m; -1 otherwise.
  int node_at(const Eigen::Vector3d& p_W, double max_dz_m) const;
  // A node with fewer than 8 neighbours: the body, a ledge or a step stops
  // the fill next to it.
  bool on_boundary(int node) const { return neighbour_begin[node + 1] - neighbour_begin[node] < 8; }
};

// Flood fill from start_W over [bounds_W] with cells of cell_m. Deterministic;
// the node order and positions are exactly those of the ground truth.
ReachableGround compute_reachable_ground(const Terrain& terrain, const Eigen::Vector3d& start_W,
                                         const Eigen::AlignedBox3d& bounds_W, double cell_m);

// The same nodes without the diagonal edges that cut a corner: an edge is
// kept only if both side cells hold a node joined to both its ends. The fill
// joins cells diagonally past a wall's corner, where the body, fitting at
// both cell centres, touches the corner in between (maze, x 89 m y 18 m).
ReachableGround without_corner_cuts(const ReachableGround& ground);

// The ground truth's view poses: node 0 (the start) and every node whose cell
// indices are multiples of round(pose_spacing_m / cell_m). The LiDAR of pose
// i is turned by (i % 2) * half an azimuth step, filling the pattern's gaps.
struct ViewPose {
  int node = 0;
  double yaw_rad = 0.0;
};
std::vector<ViewPose> view_poses(const ReachableGround& ground, double pose_spacing_m,
                                 int azimuth_samples);

// Distance from every node to the nearest boundary node along the graph
// (planar edge lengths; 0 on the boundary): how far the vehicle's centre is
// from where it stops fitting, minus at most one cell.
std::vector<float> boundary_distance_m(const ReachableGround& ground);

// Single-source shortest paths on the graph. An edge costs its 3-D length
// times the mean of its end nodes' factors (node_factor empty: 1). Stops once
// every node in `targets` is settled (targets empty: the whole graph); costs
// of nodes not settled by then may be above their final value.
struct ShortestPaths {
  std::vector<double> cost;                  // +inf where unreached
  std::vector<int> parent;                   // -1 at the source and where unreached
  std::vector<int> path_to(int node) const;  // source ... node; empty if unreached
};
ShortestPaths shortest_paths(const ReachableGround& ground, int source,
                             std::span<const float> node_factor, std::span<const int> targets = {});

// Whether the straight segment between two nodes stays on the graph: walking
// it in steps of sample_m, every cell it enters holds a neighbour of the
// previous node (the one whose surface is nearest the segment's height)
// whose boundary distance is at least min_boundary_m (the end nodes are
// exempt), and the walk ends on `to`.
bool straight_segment_on_ground(const ReachableGround& ground, std::span<const float> boundary_m,
                                int from, int to, double min_boundary_m, double sample_m);

}  // namespace oto::sim
