// Mini world: a corridor along the south wall with two rooms north of it,
// each reached through one door. The start lies inside room_a on its sweep
// loop, so the room_a route begins at the start and never leaves the room;
// the full route sweeps room_a, drives the corridor and sweeps room_b.

#include <stdexcept>

#include "oto/sim/worldgen.hpp"

namespace oto::sim {
namespace {

using Eigen::AlignedBox2d;
using Eigen::AlignedBox3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

AlignedBox2d rect(double x0, double y0, double x1, double y1) {
  return AlignedBox2d(Vector2d(x0, y0), Vector2d(x1, y1));
}

// Loop 1.2 m inside the room's walls, starting and ending at `entry` on the
// south side: the far walls are seen from 13-15 m, the floor from all sides.
std::vector<Vector3d> room_loop(const AlignedBox2d& room, double entry_x) {
  const double in = 1.2;
  const double x0 = room.min().x() + in, x1 = room.max().x() - in;
  const double y0 = room.min().y() + in, y1 = room.max().y() - in;
  return {{entry_x, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, {x0, y0, 0}, {entry_x, y0, 0}};
}

// Two clutter boxes well inside the loop (>= 1.2 m from it).
void add_clutter(WorldBuilder& builder, const AlignedBox2d& room, double height_m, Rng& rng) {
  const double margin = 1.2 + 1.2 + 0.8;  // loop inset + clearance + largest half size
  for (int k = 0; k < 2; ++k) {
    const Vector2d c(rng.uniform(room.min().x() + margin, room.max().x() - margin),
                     rng.uniform(room.min().y() + margin, room.max().y() - margin));
    const bool pillar = k == 0;
    const Vector2d half =
        pillar ? Vector2d(0.3, 0.3) : Vector2d(rng.uniform(0.4, 0.8), rng.uniform(0.3, 0.6));
    builder.add_box(AlignedBox2d(c - half, c + half), 0.0, pillar ? height_m : 1.0);
  }
}

}  // namespace

GeneratedWorld generate_mini(uint64_t seed, const MiniConfig& config) {
  Rng rng(seed);
  const double sx = config.size_x_m, sy = config.size_y_m, t = config.wall_thickness_m;
  const double h = config.wall_height_m, mid = 0.5 * sx;
  const double corridor_top = t + config.corridor_width_m;  // y of the corridor's north wall
  const AlignedBox2d corridor = rect(t, t, sx - t, corridor_top);
  const AlignedBox2d room_a = rect(t, corridor_top + t, mid - 0.5 * t, sy - t);
  const AlignedBox2d room_b = rect(mid + 0.5 * t, corridor_top + t, sx - t, sy - t);
  const double door_a = rng.uniform(room_a.min().x() + 4.0, room_a.max().x() - 4.0);
  const double door_b = rng.uniform(room_b.min().x() + 4.0, room_b.max().x() - 4.0);
  const double half_door = 0.5 * config.door_m;

  GeneratedWorld world;
  world.name = "mini";
  WorldBuilder& b = world.builder;
  b.add_box(Vector3d(0, 0, -0.3), Vector3d(sx, sy, 0));
  b.add_box(rect(0, 0, sx, t), 0, h);
  b.add_box(rect(0, sy - t, sx, sy), 0, h);
  b.add_box(rect(0, t, t, sy - t), 0, h);
  b.add_box(rect(sx - t, t, sx, sy - t), 0, h);
  // Corridor's north wall with the two doors, and the wall between the rooms.
  b.add_box(rect(t, corridor_top, door_a - half_door, corridor_top + t), 0, h);
  b.add_box(rect(door_a + half_door, corridor_top, door_b - half_door, corridor_top + t), 0, h);
  b.add_box(rect(door_b + half_door, corridor_top, sx - t, corridor_top + t), 0, h);
  b.add_box(rect(mid - 0.5 * t, corridor_top + t, mid + 0.5 * t, sy - t), 0, h);
  add_clutter(b, room_a, h, rng);
  add_clutter(b, room_b, h, rng);

  const std::vector<Vector3d> loop_a = room_loop(room_a, door_a);
  const std::vector<Vector3d> loop_b = room_loop(room_b, door_b);
  world.start_W = loop_a.front();
  world.start_yaw_deg = 0.0;
  world.extra_routes.push_back({"room_a", loop_a});
  const double corridor_y = corridor.center().y();
  world.route_W = loop_a;
  for (const Vector3d& p : {Vector3d(door_a, corridor_y, 0), Vector3d(t + 1.0, corridor_y, 0),
                            Vector3d(sx - t - 1.0, corridor_y, 0), Vector3d(door_b, corridor_y, 0)})
    world.route_W.push_back(p);
  world.route_W.insert(world.route_W.end(), loop_b.begin(), loop_b.end());
  world.route_W = split_reversals(world.builder.solids(), world.route_W, {});

  auto box3 = [h](const AlignedBox2d& r) {
    return AlignedBox3d(Vector3d(r.min().x(), r.min().y(), 0.0),
                        Vector3d(r.max().x(), r.max().y(), h));
  };
  world.regions = {
      {"room_a", box3(room_a)}, {"room_b", box3(room_b)}, {"corridor", box3(corridor)}};
  for (const Vector3d& p : loop_a)
    if (!room_a.contains(p.head<2>())) throw std::logic_error("mini: room_a route leaves room_a");
  world.bounds_W = AlignedBox3d(Vector3d(-1.0, -1.0, -0.5), Vector3d(sx + 1.0, sy + 1.0, h + 0.5));
  return world;
}

}  // namespace oto::sim
