// Maze world: a grid of square cells whose shared edges are walls, doors or
// openings. A randomized depth-first search makes every cell reachable; rooms
// (merged cell blocks) get one or two doors; the route is a depth-first walk
// over the open cell graph, so it passes through every cell centre.

#include <algorithm>
#include <cstdio>
#include <functional>

#include "oto/sim/worldgen.hpp"

namespace oto::sim {
namespace {

using Eigen::AlignedBox2d;
using Eigen::Vector2d;
using Eigen::Vector3d;

enum class EdgeKind { kWall, kOpen, kDoor };

struct Edge {
  EdgeKind kind = EdgeKind::kWall;
  double thickness_m = 0.2;
  double door_m = 0.0;
};

struct Room {
  int x0, y0, x1, y1;  // cell range, exclusive max
  int max_openings;
  int openings = 0;
};

// Cell grid with an edge record to the east and to the north of every cell.
class MazeGrid {
 public:
  MazeGrid(const MazeConfig& config, Rng& rng)
      : cfg_(config), rng_(rng), w_(config.cells_x), h_(config.cells_y) {
    east_.resize(w_ * h_);
    north_.resize(w_ * h_);
    room_of_.assign(w_ * h_, -1);
  }

  int cell(int x, int y) const { return y * w_ + x; }
  int x_of(int c) const { return c % w_; }
  int y_of(int c) const { return c / w_; }
  Vector2d centre(int c) const {
    return {(x_of(c) + 0.5) * cfg_.cell_m, (y_of(c) + 0.5) * cfg_.cell_m};
  }

  // Neighbours of c with the edge between them, east/west/north/south.
  std::vector<std::pair<int, Edge*>> neighbours(int c) {
    std::vector<std::pair<int, Edge*>> out;
    const int x = x_of(c), y = y_of(c);
    if (x + 1 < w_) out.emplace_back(cell(x + 1, y), &east_[c]);
    if (x > 0) out.emplace_back(cell(x - 1, y), &east_[cell(x - 1, y)]);
    if (y + 1 < h_) out.emplace_back(cell(x, y + 1), &north_[c]);
    if (y > 0) out.emplace_back(cell(x, y - 1), &north_[cell(x, y - 1)]);
    return out;
  }

  void place_rooms(int start_cell) {
    for (int attempt = 0; attempt < 400 && static_cast<int>(rooms_.size()) < cfg_.room_count;
         ++attempt) {
      Room r{};
      const int rw = rng_.uniform_int(2, 4), rh = rng_.uniform_int(2, 3);
      r.x0 = rng_.uniform_int(0, w_ - rw);
      r.y0 = rng_.uniform_int(0, h_ - rh);
      r.x1 = r.x0 + rw;
      r.y1 = r.y0 + rh;
      r.max_openings = rng_.chance(0.5) ? 1 : 2;
      if (room_is_free(r, start_cell)) add_room(r);
    }
  }

  // Randomized DFS spanning tree; a room edge opens only while the room has
  // openings left. Cells the limits cut off are joined afterwards.
  void carve(int start_cell) {
    std::vector<bool> seen(w_ * h_, false);
    dfs_from(start_cell, seen);
    for (bool joined = true; joined;) {
      joined = false;
      for (int c = 0; c < w_ * h_ && !joined; ++c) {
        if (seen[c]) continue;
        for (auto& [n, edge] : neighbours(c)) {
          if (!seen[n]) continue;
          open_edge(c, n, *edge);
          dfs_from(c, seen);
          joined = true;
          break;
        }
      }
    }
    add_loops();
  }

  void set_wall_thickness() {
    for (int c = 0; c < w_ * h_; ++c) {
      for (auto& [n, edge] : neighbours(c)) {
        if (n < c || edge->kind == EdgeKind::kOpen) continue;
        const bool room_wall = room_of_[c] >= 0 || room_of_[n] >= 0;
        const double u = rng_.uniform(0.0, 1.0);
        // Thick walls narrow the corridors beside them (down to 2.2 m clear).
        edge->thickness_m = room_wall ? (u < 0.7 ? 0.2 : 0.4)
                                      : (u < 0.5    ? 0.2
                                         : u < 0.75 ? 0.4
                                                    : 0.8);
      }
    }
  }

  void build(WorldBuilder& builder);
  // Clutter candidates are kept only if they leave the route its clearance.
  void add_clutter(WorldBuilder& builder, int start_cell, const std::vector<Vector3d>& route);
  std::vector<Vector3d> route(int start_cell);
  std::vector<WorldRegion> room_regions() const;

 private:
  bool room_is_free(const Room& r, int start_cell) const {
    // One free cell ring around each room keeps rooms apart and corridors around them.
    for (int y = std::max(0, r.y0 - 1); y < std::min(h_, r.y1 + 1); ++y)
      for (int x = std::max(0, r.x0 - 1); x < std::min(w_, r.x1 + 1); ++x)
        if (room_of_[cell(x, y)] >= 0) return false;
    const int sx = x_of(start_cell), sy = y_of(start_cell);
    return !(sx >= r.x0 - 1 && sx <= r.x1 && sy >= r.y0 - 1 && sy <= r.y1);
  }

  void add_room(const Room& r) {
    const int id = static_cast<int>(rooms_.size());
    rooms_.push_back(r);
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) room_of_[cell(x, y)] = id;
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        if (x + 1 < r.x1) east_[cell(x, y)].kind = EdgeKind::kOpen;
        if (y + 1 < r.y1) north_[cell(x, y)].kind = EdgeKind::kOpen;
      }
    }
  }

  bool crosses_room(int a, int b) const { return room_of_[a] != room_of_[b]; }

  bool may_open(int a, int b) const {
    for (int c : {a, b}) {
      const int r = room_of_[c];
      if (r >= 0 && crosses_room(a, b) && rooms_[r].openings >= rooms_[r].max_openings)
        return false;
    }
    return true;
  }

  void open_edge(int a, int b, Edge& edge) {
    const bool room_door = crosses_room(a, b) && (room_of_[a] >= 0 || room_of_[b] >= 0);
    if (room_door) {
      for (int c : {a, b})
        if (room_of_[c] >= 0) ++rooms_[room_of_[c]].openings;
    }
    const bool door = room_door || rng_.chance(cfg_.corridor_door_probability);
    edge.kind = door ? EdgeKind::kDoor : EdgeKind::kOpen;
    edge.door_m = door ? rng_.uniform(cfg_.door_min_m, cfg_.door_max_m) : 0.0;
  }

  void dfs_from(int root, std::vector<bool>& seen) {
    std::vector<int> stack{root};
    seen[root] = true;
    while (!stack.empty()) {
      const int c = stack.back();
      auto options = neighbours(c);
      rng_.shuffle(options);
      bool advanced = false;
      for (auto& [n, edge] : options) {
        if (seen[n]) continue;
        const bool inside_room = room_of_[c] >= 0 && room_of_[c] == room_of_[n];
        if (!inside_room && !may_open(c, n)) continue;
        if (!inside_room) open_edge(c, n, *edge);
        seen[n] = true;
        stack.push_back(n);
        advanced = true;
        break;
      }
      if (!advanced) stack.pop_back();
    }
  }

  void add_loops() {
    for (int c = 0; c < w_ * h_; ++c) {
      for (auto& [n, edge] : neighbours(c)) {
        if (n < c || edge->kind != EdgeKind::kWall) continue;
        if (room_of_[c] >= 0 || room_of_[n] >= 0) continue;
        if (rng_.chance(cfg_.loop_probability)) open_edge(c, n, *edge);
      }
    }
  }

  double post_half_m(int i, int j) const;
  void add_edge_geometry(WorldBuilder& builder, const Vector2d& v0, const Vector2d& v1,
                         const Edge& edge, double post0_m, double post1_m) const;

  const MazeConfig& cfg_;
  Rng& rng_;
  int w_, h_;
  std::vector<Edge> east_, north_;
  std::vector<int> room_of_;
  std::vector<Room> rooms_;
};

// Half size of the post at grid vertex (i, j): the thickest wall meeting there.
double MazeGrid::post_half_m(int i, int j) const {
  double t = 0.0;
  auto use = [&t](const Edge& e) {
    if (e.kind != EdgeKind::kOpen) t = std::max(t, e.thickness_m);
  };
  const double outer = cfg_.outer_wall_thickness_m;
  // Vertical line x = i, below and above the vertex.
  for (int y : {j - 1, j}) {
    if (y < 0 || y >= h_) continue;
    if (i == 0 || i == w_)
      t = std::max(t, outer);
    else
      use(east_[cell(i - 1, y)]);
  }
  // Horizontal line y = j, left and right of the vertex.
  for (int x : {i - 1, i}) {
    if (x < 0 || x >= w_) continue;
    if (j == 0 || j == h_)
      t = std::max(t, outer);
    else
      use(north_[cell(x, j - 1)]);
  }
  return 0.5 * t;
}

void MazeGrid::add_edge_geometry(WorldBuilder& builder, const Vector2d& v0, const Vector2d& v1,
                                 const Edge& edge, double post0_m, double post1_m) const {
  if (edge.kind == EdgeKind::kOpen) return;
  const Vector2d dir = (v1 - v0).normalized();
  const Vector2d normal(-dir.y(), dir.x());
  const double half_t = 0.5 * edge.thickness_m;
  auto add_piece = [&](double s0, double s1) {
    if (s1 - s0 <= 1e-6) return;
    const Vector2d a = v0 + dir * s0 - normal * half_t;
    const Vector2d b = v0 + dir * s1 + normal * half_t;
    builder.add_box(AlignedBox2d(a.cwiseMin(b), a.cwiseMax(b)), 0.0, cfg_.wall_height_m);
  };
  const double length = (v1 - v0).norm();
  if (edge.kind == EdgeKind::kWall) {
    add_piece(post0_m, length - post1_m);
    return;
  }
  // Door: centred gap, narrowed only if a post would otherwise stick into it.
  const double gap = std::min(edge.door_m, length - 2.0 * std::max(post0_m, post1_m));
  add_piece(post0_m, 0.5 * (length - gap));
  add_piece(0.5 * (length + gap), length - post1_m);
}

void MazeGrid::add_clutter(WorldBuilder& builder, int start_cell,
                           const std::vector<Vector3d>& route) {
  const double c = cfg_.cell_m;
  const ClearanceConfig clearance;
  auto add_if_clear = [&](const AlignedBox2d& footprint, double height_m) {
    const std::vector<Solid> candidate{
        make_box(Vector3d(footprint.min().x(), footprint.min().y(), 0.0),
                 Vector3d(footprint.max().x(), footprint.max().y(), height_m))};
    for (size_t i = 0; i + 1 < route.size(); ++i)
      if (segment_clearance_m(candidate, route[i], route[i + 1], clearance) <
          clearance.min_clearance_m)
        return;
    builder.add(candidate.front());
  };
  // Pillars and boxes at vertices inside rooms, away from the cell-centre lines.
  for (const Room& r : rooms_) {
    for (int j = r.y0 + 1; j < r.y1; ++j) {
      for (int i = r.x0 + 1; i < r.x1; ++i) {
        if (!rng_.chance(cfg_.room_clutter_probability)) continue;
        const Vector2d half(rng_.uniform(0.2, 0.7), rng_.uniform(0.2, 0.7));
        const double height = rng_.chance(0.5) ? cfg_.wall_height_m : rng_.uniform(0.6, 1.5);
        const Vector2d v(i * c, j * c);
        add_if_clear(AlignedBox2d(v - half, v + half), height);
      }
    }
  }
  // Crates in cell corners: at most 0.85 - post from the corner, so they stay
  // 0.65 m off the centre lines the route follows.
  for (int cell_id = 0; cell_id < w_ * h_; ++cell_id) {
    if (cell_id == start_cell || !rng_.chance(cfg_.crate_probability)) continue;
    const int qx = rng_.uniform_int(0, 1), qy = rng_.uniform_int(0, 1);
    const int vi = x_of(cell_id) + qx, vj = y_of(cell_id) + qy;
    const double post = std::max(post_half_m(vi, vj), 0.1);
    const double size = rng_.uniform(0.4, 0.85) - post;
    if (size < 0.3) continue;
    const Vector2d corner(vi * c, vj * c);
    const Vector2d inward(qx ? -1.0 : 1.0, qy ? -1.0 : 1.0);
    const Vector2d a = corner + inward * post, b = corner + inward * (post + size);
    add_if_clear(AlignedBox2d(a.cwiseMin(b), a.cwiseMax(b)), rng_.uniform(0.5, 1.2));
  }
}

void MazeGrid::build(WorldBuilder& builder) {
  const double c = cfg_.cell_m, outer = cfg_.outer_wall_thickness_m;
  builder.add_box(Vector3d(-outer, -outer, -0.3), Vector3d(w_ * c + outer, h_ * c + outer, 0.0));
  std::vector<double> post((w_ + 1) * (h_ + 1));
  for (int j = 0; j <= h_; ++j)
    for (int i = 0; i <= w_; ++i) post[j * (w_ + 1) + i] = post_half_m(i, j);
  auto post_at = [&](int i, int j) { return post[j * (w_ + 1) + i]; };
  for (int j = 0; j <= h_; ++j) {
    for (int i = 0; i <= w_; ++i) {
      const double p = post_at(i, j);
      if (p <= 0.0) continue;
      const Vector2d v(i * c, j * c), half(p, p);
      builder.add_box(AlignedBox2d(v - half, v + half), 0.0, cfg_.wall_height_m);
    }
  }
  Edge outer_wall{EdgeKind::kWall, outer, 0.0};
  for (int y = 0; y < h_; ++y) {
    for (int x = 0; x <= w_; ++x) {  // walls on the vertical line x
      const Edge& e = (x == 0 || x == w_) ? outer_wall : east_[cell(x - 1, y)];
      add_edge_geometry(builder, Vector2d(x * c, y * c), Vector2d(x * c, (y + 1) * c), e,
                        post_at(x, y), post_at(x, y + 1));
    }
  }
  for (int y = 0; y <= h_; ++y) {
    for (int x = 0; x < w_; ++x) {  // walls on the horizontal line y
      const Edge& e = (y == 0 || y == h_) ? outer_wall : north_[cell(x, y - 1)];
      add_edge_geometry(builder, Vector2d(x * c, y * c), Vector2d((x + 1) * c, y * c), e,
                        post_at(x, y), post_at(x + 1, y));
    }
  }
}

// Depth-first walk over open edges visiting every cell; the deepest branch of
// each node is walked last so the final return trip is skipped.
std::vector<Vector3d> MazeGrid::route(int start_cell) {
  std::vector<std::vector<int>> children(w_ * h_);
  std::vector<bool> seen(w_ * h_, false);
  std::function<void(int)> grow = [&](int c) {
    seen[c] = true;
    for (auto& [n, edge] : neighbours(c)) {
      if (seen[n] || edge->kind == EdgeKind::kWall) continue;
      children[c].push_back(n);
      grow(n);
    }
  };
  grow(start_cell);
  std::vector<int> height(w_ * h_, 0);
  std::function<int(int)> measure = [&](int c) {
    for (int n : children[c]) height[c] = std::max(height[c], 1 + measure(n));
    return height[c];
  };
  measure(start_cell);
  std::vector<Vector3d> out;
  std::function<void(int, bool)> walk = [&](int c, bool last) {
    auto kids = children[c];
    std::stable_sort(kids.begin(), kids.end(), [&](int a, int b) { return height[a] < height[b]; });
    for (size_t k = 0; k < kids.size(); ++k) {
      const bool final_branch = last && k + 1 == kids.size();
      out.emplace_back(centre(kids[k]).x(), centre(kids[k]).y(), 0.0);
      walk(kids[k], final_branch);
      if (!final_branch) out.emplace_back(centre(c).x(), centre(c).y(), 0.0);
    }
  };
  out.emplace_back(centre(start_cell).x(), centre(start_cell).y(), 0.0);
  walk(start_cell, true);
  for (int c = 0; c < w_ * h_; ++c)
    if (!seen[c]) throw std::logic_error("maze: cell not reachable from the start");
  return out;
}

std::vector<WorldRegion> MazeGrid::room_regions() const {
  std::vector<WorldRegion> out;
  for (size_t k = 0; k < rooms_.size(); ++k) {
    const Room& r = rooms_[k];
    char name[32];
    std::snprintf(name, sizeof(name), "room_%02zu", k);
    const double c = cfg_.cell_m;
    out.push_back({name, Eigen::AlignedBox3d(Vector3d(r.x0 * c, r.y0 * c, 0.0),
                                             Vector3d(r.x1 * c, r.y1 * c, cfg_.wall_height_m))});
  }
  return out;
}

}  // namespace

GeneratedWorld generate_maze(uint64_t seed, const MazeConfig& config) {
  Rng rng(seed);
  MazeGrid grid(config, rng);
  const int start_cell = grid.cell(0, 0);
  grid.place_rooms(start_cell);
  grid.carve(start_cell);
  grid.set_wall_thickness();

  GeneratedWorld world;
  world.name = "maze";
  grid.build(world.builder);
  const Vector2d start = grid.centre(start_cell);
  world.start_W = Vector3d(start.x(), start.y(), 0.0);
  world.start_yaw_deg = 0.0;
  const double margin = 1.0;
  world.bounds_W = Eigen::AlignedBox3d(
      Vector3d(-margin, -margin, -0.5),
      Vector3d(config.cells_x * config.cell_m + margin, config.cells_y * config.cell_m + margin,
               config.wall_height_m + 0.5));
  // Route first (walls only), then clutter that keeps clear of it.
  world.route_W = split_reversals(world.builder.solids(), grid.route(start_cell), {});
  grid.add_clutter(world.builder, start_cell, world.route_W);
  world.regions = grid.room_regions();
  return world;
}

}  // namespace oto::sim
