#include "oto/sim/reachable_ground.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <unordered_map>

namespace oto::sim {

namespace {

// The surfaces of one column of the ground grid the fill has stood on.
struct Column {
  std::vector<float> z;
  std::vector<int> node;
};

class ReachableFill {
 public:
  ReachableFill(const Terrain& terrain, const Eigen::Vector3d& start_W,
                const Eigen::AlignedBox3d& bounds_W, double cell_m)
      : terrain_(terrain), start_W_(start_W), bounds_W_(bounds_W), cell_m_(cell_m) {
    nx_ = static_cast<int>(std::ceil(bounds_W.sizes().x() / cell_m));
    ny_ = static_cast<int>(std::ceil(bounds_W.sizes().y() / cell_m));
    columns_.resize(static_cast<size_t>(nx_) * ny_);
  }

  // Breadth-first fill from the start over 8-connected cells: a cell's
  // surface is where the vehicle stands at its centre coming from a
  // neighbour (Terrain::place, the vehicle's own rule). Nodes leave the queue
  // in id order, so each one's neighbours are appended as its row.
  ReachableGround run() {
    ReachableGround g;
    g.cell_m = cell_m_;
    g.origin_W = bounds_W_.min().head<2>();
    g.nx = nx_;
    g.ny = ny_;
    const auto& b = bounds_W_;
    const int sx = static_cast<int>((start_W_.x() - b.min().x()) / cell_m_);
    const int sy = static_cast<int>((start_W_.y() - b.min().y()) / cell_m_);
    std::deque<int> open;
    g.neighbour_begin = {0};
    if (inside(sx, sy)) {
      if (const auto z = stand(sx, sy, start_W_.z())) node_for(sx, sy, *z, g, open);
    }
    while (!open.empty()) {
      const int id = open.front();
      open.pop_front();
      const auto [ix, iy] = g.cell_of_node[id];
      const double z = g.nodes_W[id].z();
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || !inside(ix + dx, iy + dy)) continue;
          const auto z_next = stand(ix + dx, iy + dy, z);
          if (!z_next) continue;
          g.neighbours.push_back(node_for(ix + dx, iy + dy, *z_next, g, open));
        }
      }
      g.neighbour_begin.push_back(static_cast<uint32_t>(g.neighbours.size()));
    }
    symmetrise(g);
    build_columns(g);
    return g;
  }

 private:
  // Surfaces closer than this in one column are one surface.
  static constexpr double kSameSurface_m = 0.05;

  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_; }
  Column& column(int ix, int iy) { return columns_[static_cast<size_t>(iy) * nx_ + ix]; }
  Eigen::Vector2d centre(int ix, int iy) const {
    return bounds_W_.min().head<2>() + Eigen::Vector2d(ix + 0.5, iy + 0.5) * cell_m_;
  }

  // Where the vehicle stands at the cell's centre coming from height z_from;
  // remembered per cell and centimetre of z_from (most neighbours of a floor
  // come from the same height).
  std::optional<double> stand(int ix, int iy, double z_from) {
    const int64_t z_cm = std::llround(z_from * 100.0);
    const uint64_t key = (static_cast<uint64_t>(iy) * nx_ + ix) << 24 ^ static_cast<uint64_t>(z_cm & 0xFFFFFF);
    const auto it = placed_.find(key);
    if (it != placed_.end() && it->second.first == z_cm) return it->second.second;
    const Eigen::Vector2d p = centre(ix, iy);
    const PlacementResult r = terrain_.place(p.x(), p.y(), z_from);
    const std::optional<double> z = r.status == Placement::kOk ? std::optional<double>(r.ground_z) : std::nullopt;
    placed_[key] = {z_cm, z};
    return z;
  }

  // The node of the cell's surface at z (a new one if the fill has not stood there).
  int node_for(int ix, int iy, double z, ReachableGround& g, std::deque<int>& open) {
    Column& c = column(ix, iy);
    for (size_t k = 0; k < c.z.size(); ++k)
      if (std::abs(c.z[k] - z) < kSameSurface_m) return c.node[k];
    c.z.push_back(static_cast<float>(z));
    c.node.push_back(-1);
    visit(ix, iy, static_cast<int>(c.z.size()) - 1, g, open);
    return c.node.back();
  }

  void visit(int ix, int iy, int k, ReachableGround& g, std::deque<int>& open) {
    Column& c = column(ix, iy);
    const int id = static_cast<int>(g.nodes_W.size());
    c.node[k] = id;
    const Eigen::Vector2d p = centre(ix, iy);
    g.nodes_W.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), c.z[k]);
    g.cell_of_node.push_back({ix, iy});
    open.push_back(id);
  }

  // Adds the reverse of every one-way edge and sorts each row: a column with
  // two surfaces near one height may be picked differently from either side,
  // and the vehicle can drive an edge both ways.
  static void symmetrise(ReachableGround& g) {
    auto has = [&](int a, int b) {
      const auto row = g.neighbours_of(a);
      return std::find(row.begin(), row.end(), b) != row.end();
    };
    std::vector<std::array<int, 2>> missing;
    for (size_t a = 0; a < g.size(); ++a)
      for (int b : g.neighbours_of(static_cast<int>(a)))
        if (!has(b, static_cast<int>(a))) missing.push_back({b, static_cast<int>(a)});
    if (!missing.empty()) {
      std::sort(missing.begin(), missing.end());
      std::vector<uint32_t> begin{0};
      std::vector<int> merged;
      merged.reserve(g.neighbours.size() + missing.size());
      auto m = missing.begin();
      for (size_t a = 0; a < g.size(); ++a) {
        const auto row = g.neighbours_of(static_cast<int>(a));
        merged.insert(merged.end(), row.begin(), row.end());
        for (; m != missing.end() && (*m)[0] == static_cast<int>(a); ++m) merged.push_back((*m)[1]);
        begin.push_back(static_cast<uint32_t>(merged.size()));
      }
      g.neighbour_begin = std::move(begin);
      g.neighbours = std::move(merged);
    }
    for (size_t a = 0; a < g.size(); ++a)
      std::sort(g.neighbours.begin() + g.neighbour_begin[a],
                g.neighbours.begin() + g.neighbour_begin[a + 1]);
  }

  static void build_columns(ReachableGround& g) {
    const size_t cells = static_cast<size_t>(g.nx) * g.ny;
    g.column_begin.assign(cells + 1, 0);
    for (const auto& [ix, iy] : g.cell_of_node)
      ++g.column_begin[static_cast<size_t>(iy) * g.nx + ix + 1];
    for (size_t i = 0; i < cells; ++i) g.column_begin[i + 1] += g.column_begin[i];
    g.column_nodes.resize(g.size());
    std::vector<uint32_t> fill(g.column_begin.begin(), g.column_begin.end() - 1);
    for (size_t id = 0; id < g.size(); ++id) {
      const auto [ix, iy] = g.cell_of_node[id];
      g.column_nodes[fill[static_cast<size_t>(iy) * g.nx + ix]++] = static_cast<int>(id);
    }
  }

  const Terrain& terrain_;
  Eigen::Vector3d start_W_;
  Eigen::AlignedBox3d bounds_W_;
  double cell_m_;
  int nx_ = 0, ny_ = 0;
  std::vector<Column> columns_;
  std::unordered_map<uint64_t, std::pair<int64_t, std::optional<double>>> placed_;
};

}  // namespace

std::span<const int> ReachableGround::nodes_in_cell(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) return {};
  const size_t c = static_cast<size_t>(iy) * nx + ix;
  return {column_nodes.data() + column_begin[c], column_nodes.data() + column_begin[c + 1]};
}

int ReachableGround::node_at(const Eigen::Vector3d& p_W, double max_dz_m) const {
  const Eigen::Vector2d local = (p_W.head<2>() - origin_W) / cell_m;
  int best = -1;
  double best_dz = max_dz_m;
  for (int id : nodes_in_cell(static_cast<int>(std::floor(local.x())),
                              static_cast<int>(std::floor(local.y())))) {
    const double dz = std::abs(nodes_W[id].z() - p_W.z());
    if (dz <= best_dz) {
      best_dz = dz;
      best = id;
    }
  }
  return best;
}

ReachableGround compute_reachable_ground(const Terrain& terrain, const Eigen::Vector3d& start_W,
                                         const Eigen::AlignedBox3d& bounds_W, double cell_m) {
  return ReachableFill(terrain, start_W, bounds_W, cell_m).run();
}

namespace {

bool joined(const ReachableGround& g, int a, int b) {
  const auto row = g.neighbours_of(a);
  return std::binary_search(row.begin(), row.end(), b);
}

// Whether some node of cell (ix, iy) is joined to both a and b.
bool side_cell_joins(const ReachableGround& g, int ix, int iy, int a, int b) {
  for (int s : g.nodes_in_cell(ix, iy))
    if (joined(g, s, a) && joined(g, s, b)) return true;
  return false;
}

}  // namespace

ReachableGround without_corner_cuts(const ReachableGround& ground) {
  ReachableGround out = ground;
  out.neighbours.clear();
  out.neighbour_begin = {0};
  for (int a = 0; a < static_cast<int>(ground.size()); ++a) {
    const auto [ax, ay] = ground.cell_of_node[a];
    for (int b : ground.neighbours_of(a)) {
      const auto [bx, by] = ground.cell_of_node[b];
      const bool diagonal = ax != bx && ay != by;
      if (!diagonal ||
          (side_cell_joins(ground, bx, ay, a, b) && side_cell_joins(ground, ax, by, a, b)))
        out.neighbours.push_back(b);
    }
    out.neighbour_begin.push_back(static_cast<uint32_t>(out.neighbours.size()));
  }
  return out;
}

std::vector<ViewPose> view_poses(const ReachableGround& ground, double pose_spacing_m,
                                 int azimuth_samples) {
  const int every = std::max(1, static_cast<int>(std::lround(pose_spacing_m / ground.cell_m)));
  const double half_step = std::numbers::pi / azimuth_samples;
  std::vector<ViewPose> poses;
  for (size_t i = 0; i < ground.size(); ++i) {
    const auto [ix, iy] = ground.cell_of_node[i];
    if (i == 0 || (ix % every == 0 && iy % every == 0))
      poses.push_back({static_cast<int>(i), static_cast<double>(poses.size() % 2) * half_step});
  }
  return poses;
}

std::vector<float> boundary_distance_m(const ReachableGround& ground) {
  using Item = std::pair<float, int>;
  std::vector<float> dist(ground.size(), std::numeric_limits<float>::infinity());
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (size_t i = 0; i < ground.size(); ++i) {
    if (!ground.on_boundary(static_cast<int>(i))) continue;
    dist[i] = 0.0f;
    open.push({0.0f, static_cast<int>(i)});
  }
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    for (int v : ground.neighbours_of(u)) {
      const float dv = d + (ground.nodes_W[v].head<2>() - ground.nodes_W[u].head<2>()).norm();
      if (dv < dist[v]) {
        dist[v] = dv;
        open.push({dv, v});
      }
    }
  }
  return dist;
}

std::vector<int> ShortestPaths::path_to(int node) const {
  std::vector<int> path;
  if (!std::isfinite(cost[node])) return path;
  for (int v = node; v != -1; v = parent[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

ShortestPaths shortest_paths(const ReachableGround& ground, int source,
                             std::span<const float> node_factor, std::span<const int> targets) {
  using Item = std::pair<double, int>;
  ShortestPaths sp;
  sp.cost.assign(ground.size(), std::numeric_limits<double>::infinity());
  sp.parent.assign(ground.size(), -1);
  std::vector<uint8_t> is_target(targets.empty() ? 0 : ground.size(), 0);
  size_t remaining = 0;
  for (int t : targets) remaining += is_target[t] ? 0 : (is_target[t] = 1);
  auto factor = [&](int v) {
    return node_factor.empty() ? 1.0 : static_cast<double>(node_factor[v]);
  };
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  sp.cost[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > sp.cost[u]) continue;
    if (!is_target.empty() && is_target[u] && --remaining == 0) break;
    for (int v : ground.neighbours_of(u)) {
      const double length = (ground.nodes_W[v] - ground.nodes_W[u]).cast<double>().norm();
      const double dv = d + length * 0.5 * (factor(u) + factor(v));
      if (dv < sp.cost[v]) {
        sp.cost[v] = dv;
        sp.parent[v] = u;
        open.push({dv, v});
      }
    }
  }
  return sp;
}

namespace {

// The neighbour of `from` in cell (ix, iy) whose surface is closest to z, or -1.
int neighbour_in_cell(const ReachableGround& ground, int from, int ix, int iy, double z) {
  int best = -1;
  double best_dz = std::numeric_limits<double>::infinity();
  for (int v : ground.neighbours_of(from)) {
    if (ground.cell_of_node[v] != std::array<int, 2>{ix, iy}) continue;
    const double dz = std::abs(ground.nodes_W[v].z() - z);
    if (dz < best_dz) {
      best_dz = dz;
      best = v;
    }
  }
  return best;
}

}  // namespace

bool straight_segment_on_ground(const ReachableGround& ground, std::span<const float> boundary_m,
                                int from, int to, double min_boundary_m, double sample_m) {
  const Eigen::Vector3d a = ground.nodes_W[from].cast<double>(),
                        b = ground.nodes_W[to].cast<double>();
  const double length = (b - a).head<2>().norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / sample_m)));
  int current = from;
  for (int s = 1; s <= steps; ++s) {
    const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(s) / steps);
    const Eigen::Vector2d local = (p.head<2>() - ground.origin_W) / ground.cell_m;
    const int ix = static_cast<int>(std::floor(local.x())),
              iy = static_cast<int>(std::floor(local.y()));
    if (ground.cell_of_node[current] == std::array<int, 2>{ix, iy}) continue;
    const int next = neighbour_in_cell(ground, current, ix, iy, p.z());
    if (next < 0) return false;
    if (next != to && boundary_m[next] < min_boundary_m) return false;
    current = next;
  }
  return current == to;
}

}  // namespace oto::sim
