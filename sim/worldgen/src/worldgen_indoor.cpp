// Indoor world: free space (lobbies, corridors, dead-end stubs, rooms) is
// painted on a raster; walls are the raster cells bordering free space, merged
// into boxes, under one ceiling slab. Nodes sit on a jittered grid; corridors
// run along grid lines, so every corridor is straight and the route simply
// follows node lines, detouring through each room's door.

#include <algorithm>
#include <cstdio>
#include <functional>

#include "oto/sim/worldgen.hpp"

namespace oto::sim {
namespace {

using Eigen::AlignedBox2d;
using Eigen::Vector2d;
using Eigen::Vector3d;

struct IRect {  // half-open raster cell range
  int x0, y0, x1, y1;
  IRect grown(int d) const { return {x0 - d, y0 - d, x1 + d, y1 + d}; }
};

struct Node {
  int cx, cy;          // raster line coordinates of the node centre
  int half_x, half_y;  // half size of the lobby or junction, cells
  bool lobby;
};

// A straight corridor piece: along `axis` (0 = x, 1 = y) on raster line `line`,
// covering along-range [s0, s1) outside the node areas; rooms hang off it.
struct Corridor {
  int axis, line, s0, s1, lo, hi;  // lo/hi: perpendicular free range
};

struct IndoorRoom {
  IRect rect;
  int corridor;
  int door0;  // first raster cell of the 3-cell door along the corridor axis
  bool plus_side;
};

class IndoorPlan {
 public:
  IndoorPlan(const IndoorConfig& config, Rng& rng) : cfg_(config), rng_(rng) {
    nx_ = static_cast<int>(config.size_x_m / config.raster_m + 0.5);
    ny_ = static_cast<int>(config.size_y_m / config.raster_m + 0.5);
    free_.assign(nx_ * ny_, 0);
  }

  void make_nodes();
  void make_edges();
  void make_stubs();
  void make_rooms();
  void build(WorldBuilder& builder) const;
  std::vector<Vector3d> route() const;
  std::vector<WorldRegion> regions() const;
  Vector3d node_centre(int n) const { return {m(nodes_[n].cx), m(nodes_[n].cy), 0.0}; }

 private:
  double m(double cells) const { return cells * cfg_.raster_m; }
  int node_id(int i, int j) const { return j * cfg_.nodes_x + i; }
  bool is_free(int x, int y) const {
    return x >= 0 && y >= 0 && x < nx_ && y < ny_ && free_[y * nx_ + x];
  }
  void paint(const IRect& r) {
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) free_[y * nx_ + x] = 1;
  }
  // Fits inside the building (2-cell margin) without touching free space.
  bool fits(const IRect& r) const {
    if (r.x0 < 3 || r.y0 < 3 || r.x1 > nx_ - 3 || r.y1 > ny_ - 3) return false;
    const IRect g = r.grown(1);
    for (int y = g.y0; y < g.y1; ++y)
      for (int x = g.x0; x < g.x1; ++x)
        if (is_free(x, y)) return false;
    return true;
  }
  IRect node_rect(const Node& n) const {
    return {n.cx - n.half_x, n.cy - n.half_y, n.cx + n.half_x, n.cy + n.half_y};
  }
  int random_width() { return rng_.uniform_int(4, 6); }  // 2.0 .. 3.0 m
  // The door's 3 raster cells in the wall between the room and its corridor.
  IRect door_rect(const IndoorRoom& r) const {
    const Corridor& c = corridors_[r.corridor];
    const int wall = r.plus_side ? c.hi : c.lo - 1;
    return c.axis == 0 ? IRect{r.door0, wall, r.door0 + 3, wall + 1}
                       : IRect{wall, r.door0, wall + 1, r.door0 + 3};
  }
  IRect corridor_rect(const Corridor& c) const {
    return c.axis == 0 ? IRect{c.s0, c.lo, c.s1, c.hi} : IRect{c.lo, c.s0, c.hi, c.s1};
  }
  void append_corridor(std::vector<Vector3d>& out, int corridor, bool forward) const;
  void append_room_loop(std::vector<Vector3d>& out, const IndoorRoom& room) const;
  void append_lobby_sweep(std::vector<Vector3d>& out, int n) const;

  const IndoorConfig& cfg_;
  Rng& rng_;
  int nx_, ny_;
  std::vector<uint8_t> free_;
  std::vector<Node> nodes_;
  struct Link {
    int a, b, corridor;
    bool tree;
  };
  std::vector<Link> links_;
  struct Stub {
    int node, corridor;
    bool forward;  // true: the stub grows towards +axis from the node
  };
  std::vector<Stub> stubs_;
  std::vector<Corridor> corridors_;
  std::vector<IndoorRoom> rooms_;
};

void IndoorPlan::make_nodes() {
  const int cols = cfg_.nodes_x, rows = cfg_.nodes_y;
  const double pitch_x = (cfg_.size_x_m - 28.0) / (cols - 1);
  const double pitch_y = (cfg_.size_y_m - 28.0) / (rows - 1);
  std::vector<int> lx(cols), ly(rows);  // jittered grid lines
  for (int i = 0; i < cols; ++i)
    lx[i] = static_cast<int>((14.0 + pitch_x * i) / cfg_.raster_m) + rng_.uniform_int(-4, 4);
  for (int j = 0; j < rows; ++j)
    ly[j] = static_cast<int>((14.0 + pitch_y * j) / cfg_.raster_m) + rng_.uniform_int(-4, 4);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      Node n{lx[i], ly[j], 3, 3, rng_.chance(cfg_.lobby_probability)};
      if (n.lobby) {
        static constexpr int kHalves[] = {10, 15, 15, 20};  // 5, 7.5, 10 m
        n.half_x = kHalves[rng_.uniform_int(0, 3)];
        n.half_y = kHalves[rng_.uniform_int(0, 3)];
      }
      nodes_.push_back(n);
    }
  }
  // Shrink lobbies that would leave less than 4 m of corridor to a neighbour.
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      Node& n = nodes_[node_id(i, j)];
      if (i + 1 < cols) {
        Node& e = nodes_[node_id(i + 1, j)];
        while (e.cx - n.cx - n.half_x - e.half_x < 8 && std::max(n.half_x, e.half_x) > 10)
          (n.half_x >= e.half_x ? n.half_x : e.half_x) -= 5;
      }
      if (j + 1 < rows) {
        Node& s = nodes_[node_id(i, j + 1)];
        while (s.cy - n.cy - n.half_y - s.half_y < 8 && std::max(n.half_y, s.half_y) > 10)
          (n.half_y >= s.half_y ? n.half_y : s.half_y) -= 5;
      }
    }
  }
  for (const Node& n : nodes_) paint(node_rect(n));
}

void IndoorPlan::make_edges() {
  const int cols = cfg_.nodes_x, rows = cfg_.nodes_y;
  std::vector<std::pair<int, int>> candidates;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      if (i + 1 < cols) candidates.emplace_back(node_id(i, j), node_id(i + 1, j));
      if (j + 1 < rows) candidates.emplace_back(node_id(i, j), node_id(i, j + 1));
    }
  }
  rng_.shuffle(candidates);
  // Random Kruskal: a spanning tree, then a few extra links for loops.
  std::vector<int> parent(nodes_.size());
  for (size_t k = 0; k < parent.size(); ++k) parent[k] = static_cast<int>(k);
  std::function<int(int)> root = [&](int k) {
    return parent[k] == k ? k : parent[k] = root(parent[k]);
  };
  for (const auto& [a, b] : candidates) {
    const bool tree = root(a) != root(b);
    if (!tree && !rng_.chance(cfg_.extra_edge_probability)) continue;
    if (tree) parent[root(a)] = root(b);
    const Node &na = nodes_[a], &nb = nodes_[b];
    Corridor c{};
    c.axis = na.cy == nb.cy ? 0 : 1;
    const int w = random_width();
    c.line = c.axis == 0 ? na.cy : na.cx;
    c.lo = c.line - w / 2;
    c.hi = c.lo + w;
    c.s0 = c.axis == 0 ? na.cx + na.half_x : na.cy + na.half_y;
    c.s1 = c.axis == 0 ? nb.cx - nb.half_x : nb.cy - nb.half_y;
    corridors_.push_back(c);
    paint(corridor_rect(c));
    links_.push_back({a, b, static_cast<int>(corridors_.size()) - 1, tree});
  }
}

void IndoorPlan::make_stubs() {
  for (size_t n = 0; n < nodes_.size(); ++n) {
    const Node& node = nodes_[n];
    for (int dir = 0; dir < 4; ++dir) {  // +x, -x, +y, -y
      if (!rng_.chance(cfg_.stub_probability)) continue;
      const int axis = dir / 2;
      const bool forward = dir % 2 == 0;
      const int half = axis == 0 ? node.half_x : node.half_y;
      const int centre = axis == 0 ? node.cx : node.cy;
      const int length = rng_.uniform_int(12, 28);  // 6 .. 14 m
      const int w = random_width();
      Corridor c{};
      c.axis = axis;
      c.line = axis == 0 ? node.cy : node.cx;
      c.lo = c.line - w / 2;
      c.hi = c.lo + w;
      c.s0 = forward ? centre + half : centre - half - length;
      c.s1 = forward ? centre + half + length : centre - half;
      // The part beyond the node must not touch other free space.
      Corridor probe = c;
      if (forward)
        probe.s0 += 1;
      else
        probe.s1 -= 1;
      if (!fits(corridor_rect(probe))) continue;
      corridors_.push_back(c);
      paint(corridor_rect(c));
      stubs_.push_back({static_cast<int>(n), static_cast<int>(corridors_.size()) - 1, forward});
    }
  }
}

void IndoorPlan::make_rooms() {
  for (size_t k = 0; k < corridors_.size(); ++k) {
    const Corridor c = corridors_[k];
    for (const bool plus : {false, true}) {
      int s = c.s0 + 2;
      while (s + 8 <= c.s1 - 2) {
        const int along = std::min(rng_.uniform_int(8, 18), c.s1 - 2 - s);
        const int depth = rng_.uniform_int(8, 16);
        if (along < 8 || !rng_.chance(cfg_.room_probability)) {
          s += 4;
          continue;
        }
        const int p0 = plus ? c.hi + 1 : c.lo - 1 - depth;
        const IRect r =
            c.axis == 0 ? IRect{s, p0, s + along, p0 + depth} : IRect{p0, s, p0 + depth, s + along};
        if (!fits(r)) {
          s += 4;
          continue;
        }
        paint(r);
        // Door of 3 cells through the one-cell wall, centred on the room.
        const int d0 = s + along / 2 - 1;
        rooms_.push_back({r, static_cast<int>(k), d0, plus});
        paint(door_rect(rooms_.back()));
        s += along + 2 + rng_.uniform_int(0, 6);
      }
    }
  }
}

void IndoorPlan::build(WorldBuilder& builder) const {
  const double sx = cfg_.size_x_m, sy = cfg_.size_y_m, h = cfg_.wall_height_m;
  builder.add_box(Vector3d(0, 0, -0.3), Vector3d(sx, sy, 0.0));
  builder.add_box(Vector3d(0, 0, h), Vector3d(sx, sy, h + cfg_.ceiling_thickness_m));
  // Wall cells: solid cells next to free space; merged greedily into boxes.
  std::vector<uint8_t> wall(nx_ * ny_, 0);
  for (int y = 0; y < ny_; ++y) {
    for (int x = 0; x < nx_; ++x) {
      if (is_free(x, y)) continue;
      for (int dy = -1; dy <= 1 && !wall[y * nx_ + x]; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (is_free(x + dx, y + dy)) wall[y * nx_ + x] = 1;
    }
  }
  for (int y = 0; y < ny_; ++y) {
    for (int x = 0; x < nx_; ++x) {
      if (!wall[y * nx_ + x]) continue;
      int x1 = x;
      while (x1 < nx_ && wall[y * nx_ + x1]) ++x1;
      int y1 = y + 1;
      auto row_full = [&](int yy) {
        for (int xx = x; xx < x1; ++xx)
          if (!wall[yy * nx_ + xx]) return false;
        return true;
      };
      while (y1 < ny_ && row_full(y1)) ++y1;
      for (int yy = y; yy < y1; ++yy)
        for (int xx = x; xx < x1; ++xx) wall[yy * nx_ + xx] = 0;
      builder.add_box(AlignedBox2d(Vector2d(m(x), m(y)), Vector2d(m(x1), m(y1))), 0.0, h);
    }
  }
  // Pillars in lobbies on a 5 m lattice offset from the centre lines, so the
  // corridors entering along those lines and the route stay clear.
  for (const Node& n : nodes_) {
    if (!n.lobby) continue;
    for (double ox : {-7.5, -2.5, 2.5, 7.5}) {
      for (double oy : {-7.5, -2.5, 2.5, 7.5}) {
        if (std::abs(ox) > m(n.half_x) - 2.0 || std::abs(oy) > m(n.half_y) - 2.0) continue;
        const Vector2d c(m(n.cx) + ox, m(n.cy) + oy), half(0.3, 0.3);
        builder.add_box(AlignedBox2d(c - half, c + half), 0.0, h);
      }
    }
  }
  // Lintels over the room doors (2.1 m clear), as in real buildings; they
  // also keep room ceilings from being glimpsed through the door at a slant.
  for (const IndoorRoom& r : rooms_) {
    const IRect d = door_rect(r);
    builder.add_box(AlignedBox2d(Vector2d(m(d.x0), m(d.y0)), Vector2d(m(d.x1), m(d.y1))),
                    cfg_.door_height_m, h);
  }
  // A table in the middle of larger rooms.
  for (const IndoorRoom& r : rooms_) {
    if (r.rect.x1 - r.rect.x0 < 12 || r.rect.y1 - r.rect.y0 < 12) continue;
    const Vector2d c(m(0.5 * (r.rect.x0 + r.rect.x1)), m(0.5 * (r.rect.y0 + r.rect.y1)));
    builder.add_box(AlignedBox2d(c - Vector2d(0.8, 0.4), c + Vector2d(0.8, 0.4)), 0.0, 0.75);
  }
}

void IndoorPlan::append_room_loop(std::vector<Vector3d>& out, const IndoorRoom& room) const {
  // Work in (along, across) corridor coordinates; the loop runs 0.6 m inside
  // the walls so the far walls are seen from as far away as the room allows.
  const Corridor& c = corridors_[room.corridor];
  const int a = c.axis, p = 1 - a;
  const IRect& r = room.rect;
  const double lo[2] = {m(r.x0), m(r.y0)}, hi[2] = {m(r.x1), m(r.y1)};
  const double inset = 0.6;
  const double a0 = lo[a] + inset, a1 = hi[a] - inset;
  const double entry = room.plus_side ? lo[p] + inset : hi[p] - inset;
  const double far = room.plus_side ? hi[p] - inset : lo[p] + inset;
  auto at = [&](double along, double across) {
    Vector3d v(0, 0, 0);
    v(a) = along;
    v(p) = across;
    return v;
  };
  const double line = m(c.line), door = m(room.door0 + 1.5);
  for (const Vector3d& v : {at(door, line), at(door, entry), at(a0, entry), at(a0, far),
                            at(a1, far), at(a1, entry), at(door, entry), at(door, line)})
    out.push_back(v);
}

// Loops every room hanging off `corridor`, in the order they are passed.
void IndoorPlan::append_corridor(std::vector<Vector3d>& out, int corridor, bool forward) const {
  std::vector<const IndoorRoom*> on;
  for (const IndoorRoom& r : rooms_)
    if (r.corridor == corridor) on.push_back(&r);
  std::stable_sort(on.begin(), on.end(), [forward](const IndoorRoom* x, const IndoorRoom* y) {
    return forward ? x->door0 < y->door0 : x->door0 > y->door0;
  });
  for (const IndoorRoom* r : on) append_room_loop(out, *r);
}

void IndoorPlan::append_lobby_sweep(std::vector<Vector3d>& out, int n) const {
  const Node& node = nodes_[n];
  if (!node.lobby) return;
  // The 5 m lattice between the pillar rows, if the lobby is big enough.
  const bool wide = m(node.half_x) - 2.5 >= 5.0, deep = m(node.half_y) - 2.5 >= 5.0;
  std::vector<Vector2d> offsets;
  if (wide && deep) {
    offsets = {{5, 0}, {5, 5}, {0, 5}, {-5, 5}, {-5, 0}, {-5, -5}, {0, -5}, {5, -5}, {5, 0}};
  } else if (wide) {
    offsets = {{5, 0}, {-5, 0}};
  } else if (deep) {
    offsets = {{0, 5}, {0, -5}};
  } else {
    return;
  }
  const Vector3d c = node_centre(n);
  for (const Vector2d& o : offsets) out.push_back(c + Vector3d(o.x(), o.y(), 0.0));
  out.push_back(c);
}

// Depth-first over the node graph: tree links lead to new nodes, extra links
// and stubs are driven out and back, rooms are looped on the way out.
std::vector<Vector3d> IndoorPlan::route() const {
  std::vector<Vector3d> out{node_centre(0)};
  std::vector<bool> visited(nodes_.size(), false), covered(links_.size(), false);
  std::function<void(int)> visit = [&](int n) {
    visited[n] = true;
    append_lobby_sweep(out, n);
    for (size_t k = 0; k < links_.size(); ++k) {
      const Link& l = links_[k];
      if (covered[k] || (l.a != n && l.b != n)) continue;
      const int other = l.a == n ? l.b : l.a;
      if (l.tree && visited[other]) continue;
      covered[k] = true;
      append_corridor(out, l.corridor, l.a == n);
      out.push_back(node_centre(other));
      if (l.tree) visit(other);
      out.push_back(node_centre(n));
    }
    for (const Stub& s : stubs_) {
      if (s.node != n) continue;
      const Corridor& c = corridors_[s.corridor];
      append_corridor(out, s.corridor, s.forward);
      const double end = s.forward ? m(c.s1) - 1.0 : m(c.s0) + 1.0;
      Vector3d tip = node_centre(n);
      tip(c.axis) = end;
      out.push_back(tip);
      out.push_back(node_centre(n));
    }
  };
  visit(0);
  for (bool v : visited)
    if (!v) throw std::logic_error("indoor: node not reachable from the start");
  return out;
}

std::vector<WorldRegion> IndoorPlan::regions() const {
  std::vector<WorldRegion> out;
  const double h = cfg_.wall_height_m;
  auto box = [&](const IRect& r) {
    return Eigen::AlignedBox3d(Vector3d(m(r.x0), m(r.y0), 0.0), Vector3d(m(r.x1), m(r.y1), h));
  };
  char name[32];
  for (size_t k = 0; k < nodes_.size(); ++k) {
    if (!nodes_[k].lobby) continue;
    std::snprintf(name, sizeof(name), "lobby_%02zu", k);
    out.push_back({name, box(node_rect(nodes_[k]))});
  }
  for (size_t k = 0; k < rooms_.size(); ++k) {
    std::snprintf(name, sizeof(name), "room_%02zu", k);
    out.push_back({name, box(rooms_[k].rect)});
  }
  return out;
}

}  // namespace

GeneratedWorld generate_indoor(uint64_t seed, const IndoorConfig& config) {
  Rng rng(seed);
  IndoorPlan plan(config, rng);
  plan.make_nodes();
  plan.make_edges();
  plan.make_stubs();
  plan.make_rooms();

  GeneratedWorld world;
  world.name = "indoor";
  plan.build(world.builder);
  world.start_W = plan.node_centre(0);
  world.start_yaw_deg = 0.0;
  world.bounds_W =
      Eigen::AlignedBox3d(Vector3d(-1.0, -1.0, -0.5),
                          Vector3d(config.size_x_m + 1.0, config.size_y_m + 1.0,
                                   config.wall_height_m + config.ceiling_thickness_m + 0.5));
  world.route_W = split_reversals(world.builder.solids(), plan.route(), {});
  world.regions = plan.regions();
  return world;
}

}  // namespace oto::sim
