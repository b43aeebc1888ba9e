// Rough world: structure (outer walls, north rooms, turned rooms, platform),
// the route and the regions. The plan is described in rough_plan.hpp and
// worlds/README.md; features are placed in worldgen_rough_features.cpp.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "rough_plan.hpp"

namespace oto::sim {
namespace rough {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

AlignedBox2d rect(double x0, double y0, double x1, double y1) {
  return AlignedBox2d(Vector2d(x0, y0), Vector2d(x1, y1));
}

Solid box(const AlignedBox2d& r, double z0, double z1) {
  return make_box(Vector3d(r.min().x(), r.min().y(), z0), Vector3d(r.max().x(), r.max().y(), z1));
}

// Door centres on walls along the grid lie on the centres of the ground
// truth's 0.25 m cells (the bounds start at whole metres). The flood fill
// places the body only at cell centres, and through a 0.70 m door the centre
// must stay within 5 cm of the door's middle: off the lattice the fill
// would call a door closed that the vehicle drives through.
double on_cell_centres(double x) { return 0.125 + 0.25 * std::round((x - 0.125) / 0.25); }

std::string door_region(double width_m) {
  char name[48];
  std::snprintf(name, sizeof(name), "room_door_%.2fm", width_m);
  return name;
}

WorldRegion region(const std::string& name, const AlignedBox2d& r, double z0, double z1) {
  return {name, Eigen::AlignedBox3d(Vector3d(r.min().x(), r.min().y(), z0),
                                    Vector3d(r.max().x(), r.max().y(), z1))};
}

}  // namespace

RoughPlan::RoughPlan(uint64_t seed, const RoughConfig& config) : cfg_(config), rng_(seed) {
  if (cfg_.grid_door_widths_m.size() != 4 || cfg_.turned_door_widths_m.size() != 2)
    throw std::invalid_argument("rough: needs 4 grid door widths and 2 turned door widths");
  const double sx = cfg_.size_x_m, sy = cfg_.size_y_m;
  t_ = cfg_.wall_thickness_m;
  h_ = cfg_.wall_height_m;
  rooms_face_y_ = sy - t_ - cfg_.room_depth_m - t_;  // south face of the north rooms' wall
  lane_north_y_ = rooms_face_y_ - 0.8;
  split_y_ = 0.5 * (t_ + rooms_face_y_);
  lane_south_y_ = t_ + 1.5;
  mid_y_ = 0.5 * (lane_south_y_ + split_y_);
  lane_w_x_ = t_ + 1.3;
  lane_e_x_ = sx - t_ - 1.3;
  for (int k = 0; k <= 3; ++k) columns_x_.push_back(t_ + k * (sx - 2.0 * t_) / 3.0);
  // A serpentine over row 1, then the lane between the rows, then the lane in
  // front of the north rooms.
  lanes_W_ = {{lane_w_x_, lane_south_y_, 0}, {lane_e_x_, lane_south_y_, 0},
              {lane_e_x_, mid_y_, 0},        {lane_w_x_, mid_y_, 0},
              {lane_w_x_, split_y_, 0},      {lane_e_x_, split_y_, 0},
              {lane_e_x_, lane_north_y_, 0}, {lane_w_x_, lane_north_y_, 0}};
}

void RoughPlan::add(const Solid& solid, RoughKind kind) {
  out_.world.builder.add(solid);
  out_.kinds.push_back(kind);
}

AlignedBox2d RoughPlan::row_area(int row, int column) const {
  const double x0 = column == 0 ? t_ + 0.3 : columns_x_[column];
  const double x1 = column == 2 ? cfg_.size_x_m - t_ - 0.3 : columns_x_[column + 1];
  return row == 0 ? rect(x0, t_ + 0.3, x1, split_y_) : rect(x0, split_y_, x1, rooms_face_y_ - 0.3);
}

namespace {
double path_distance(const std::vector<Vector3d>& path, const Polygon& footprint) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < path.size(); ++i)
    best = std::min(best, segment_polygon_distance(path[i].head<2>(), path[i + 1].head<2>(),
                                                   footprint));
  return best;
}
}  // namespace

double RoughPlan::route_distance(const Polygon& footprint) const {
  return path_distance(route_W_, footprint);
}
double RoughPlan::lane_distance(const Polygon& footprint) const {
  return path_distance(lanes_W_, footprint);
}

void RoughPlan::door_crossing(const Vector3d& outside_W, const Vector3d& inside_W, double door_m) {
  // Driven on the door's centre line the jambs are door_m / 2 away; 2 cm of
  // that is left for rounding.
  out_.world.clearance_exceptions.push_back({outside_W, inside_W, 0.5 * door_m - 0.02});
}

void RoughPlan::outer_walls() {
  const double sx = cfg_.size_x_m, sy = cfg_.size_y_m;
  add(box(rect(0, 0, sx, t_), 0, h_), RoughKind::kWall);
  add(box(rect(0, sy - t_, sx, sy), 0, h_), RoughKind::kWall);
  add(box(rect(0, t_, t_, sy - t_), 0, h_), RoughKind::kWall);
  add(box(rect(sx - t_, t_, sx, sy - t_), 0, h_), RoughKind::kWall);
}

void RoughPlan::north_rooms() {
  const double sx = cfg_.size_x_m, sy = cfg_.size_y_m;
  const double y0 = rooms_face_y_, y1 = rooms_face_y_ + t_;  // the rooms' south wall
  std::vector<double> widths = cfg_.grid_door_widths_m;
  rng_.shuffle(widths);
  const double pitch = (sx - 2.0 * t_) / 4.0;
  double wall_x = t_;  // west end of the next piece of the south wall
  for (int k = 0; k < 4; ++k) {
    const double a = k == 0 ? t_ : t_ + k * pitch + 0.5 * t_;
    const double b = k == 3 ? sx - t_ : t_ + (k + 1) * pitch - 0.5 * t_;
    const AlignedBox2d room = rect(a, y1, b, sy - t_);
    north_rooms_.push_back(room);
    if (k > 0) add(box(rect(a - t_, y1, a, sy - t_), 0, h_), RoughKind::kWall);
    const double w = widths[k];
    const double xd = on_cell_centres(rng_.uniform(a + 1.5, b - 1.5));
    add(box(rect(wall_x, y0, xd - 0.5 * w, y1), 0, h_), RoughKind::kWall);
    wall_x = xd + 0.5 * w;
    RoughDoor door{door_region(w), w, Vector2d(xd, 0.5 * (y0 + y1)), Vector2d::UnitX(), true,
                   w >= cfg_.route_door_min_m - 1e-9};
    out_.world.regions.push_back(region(door.region, room, cfg_.pit_floor_z_m - 0.5, h_));
    if (door.on_route) {
      // In on the door's centre line, a loop 0.9 m inside the walls, out again.
      const Vector3d out_p(xd, lane_north_y_, 0), in_p(xd, y1 + 0.9, 0);
      const double xa = a + 0.9, xb = b - 0.9, yb = sy - t_ - 0.9;
      north_visits_.push_back({xd,
                               {out_p, in_p, {xb, in_p.y(), 0}, {xb, yb, 0}, {xa, yb, 0},
                                {xa, in_p.y(), 0}, in_p, out_p}});
      door_crossing(out_p, in_p, w);
    }
    out_.doors.push_back(door);
  }
  add(box(rect(wall_x, y0, sx - t_, y1), 0, h_), RoughKind::kWall);
}

void RoughPlan::turned_room(int column, double w) {
  // 0.8 m off the column's sides, clear of the platform's lane leg.
  AlignedBox2d area = row_area(1, column);
  area.min().x() += 0.8;
  area.max().x() -= 0.8;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const double width = rng_.uniform(4.5, 6.0), depth = rng_.uniform(4.0, 5.0);
    double yaw = rng_.uniform(cfg_.turned_room_min_yaw_deg, cfg_.turned_room_max_yaw_deg) * kDeg;
    if (rng_.chance(0.5)) yaw = -yaw;
    const Vector2d c = point_in(area);
    const double ud = rng_.uniform(-0.5 * width + 1.0, 0.5 * width - 1.0);
    // Room frame: u along the door wall, n out of the room through the door.
    const Vector2d u(std::cos(yaw), std::sin(yaw)), n(std::sin(yaw), -std::cos(yaw));
    const double hu = 0.5 * (width + t_), hn = 0.5 * (depth + t_);  // wall centre lines
    auto at = [&](double su, double sn) { return Vector2d(c + su * u + sn * n); };
    auto at3 = [&](double su, double sn) {
      const Vector2d p = at(su, sn);
      return Vector3d(p.x(), p.y(), 0.0);
    };
    const double e = 0.5 * t_;  // door and back walls cover the corners
    std::vector<Solid> walls{
        make_wall(at(-hu - e, hn), at(ud - 0.5 * w, hn), t_, 0, h_),
        make_wall(at(ud + 0.5 * w, hn), at(hu + e, hn), t_, 0, h_),
        make_wall(at(-hu - e, -hn), at(hu + e, -hn), t_, 0, h_),
        make_wall(at(-hu, -hn + e), at(-hu, hn - e), t_, 0, h_),
        make_wall(at(hu, -hn + e), at(hu, hn - e), t_, 0, h_)};
    const Polygon outer{at(-hu - e, -hn - e), at(hu + e, -hn - e), at(hu + e, hn + e),
                        at(-hu - e, hn + e)};
    AlignedBox2d extent;
    for (const Vector2d& p : outer) extent.extend(p);
    const Vector3d o2 = at3(ud, hn + 2.0), o = at3(ud, hn + 0.9), in = at3(ud, hn - 1.0);
    const Vector3d lane(o2.x(), split_y_, 0);
    if (!area.contains(extent) || lane_distance(outer) < cfg_.feature_clearance_m ||
        o2.x() < columns_x_[column] + 0.8 || o2.x() > columns_x_[column + 1] - 0.8 ||
        o2.y() < split_y_ + 0.5)
      continue;
    // In on the door's line to the room's middle, along the middle line
    // through the centre (the region is a square about it), round the far
    // side 1 m inside the wall lines, back to the door and out.
    const double side = ud <= 0.0 ? hu - 1.0 : -(hu - 1.0);
    Visit visit{o2.x(),
                {lane, o2, o, in, at3(ud, 0.0), at3(side, 0.0), at3(side, -hn + 1.0),
                 at3(-side, -hn + 1.0), at3(-side, hn - 1.0), in, o, o2, lane}};
    const bool on_route = w >= cfg_.route_door_min_m - 1e-9;
    if (on_route) {
      try {
        check_route_clearance(walls, visit.points_W, "turned room", {},
                              {{o, in, 0.5 * w - 0.02}});
      } catch (const std::runtime_error&) {
        continue;
      }
      hall_visits_.push_back(visit);
      door_crossing(o, in, w);
    }
    for (const Solid& s : walls) add(s, RoughKind::kRoomWall);
    taken_.push_back(outer);
    out_.doors.push_back({door_region(w), w, at(ud, hn), u, false, on_route});
    // Regions are axis-aligned: the largest square about the centre inside the room.
    const double half = 0.5 * std::min(width, depth) / (std::abs(u.x()) + std::abs(u.y()));
    out_.world.regions.push_back(region(door_region(w),
                                        rect(c.x() - half, c.y() - half, c.x() + half, c.y() + half),
                                        cfg_.pit_floor_z_m - 0.5, h_));
    return;
  }
  throw std::logic_error("rough: no room for a turned room");
}

void RoughPlan::platform() {
  const double hp = rng_.uniform(cfg_.platform_min_height_m, cfg_.platform_max_height_m);
  const double grade = rng_.uniform(cfg_.ramp_min_grade, cfg_.ramp_max_grade);
  const double ramp_m = (hp - cfg_.ramp_kerb_m) / grade;
  const double wp = rng_.uniform(4.0, 5.0), dp = rng_.uniform(3.5, 4.5);
  const double x_lo = columns_x_[1] + 1.1, x_hi = columns_x_[2] - 0.5;  // foot - 0.8 in the column
  const double slack = x_hi - x_lo - ramp_m - wp;
  if (slack < 0.0) throw std::logic_error("rough: platform and ramp do not fit their area");
  const double foot = x_lo + rng_.uniform(0.0, slack), px0 = foot + ramp_m, px1 = px0 + wp;
  const double y_lo = split_y_ + cfg_.feature_clearance_m;
  const double y_hi = lane_north_y_ - cfg_.feature_clearance_m;
  const double py0 = rng_.uniform(y_lo, y_hi - dp), py1 = py0 + dp;
  const double hw = 0.5 * cfg_.ramp_width_m;
  const double ry = rng_.uniform(py0 + hw + 0.05, py1 - hw - 0.05);
  out_.platform_W = rect(px0, py0, px1, py1);
  out_.platform_height_m = hp;
  out_.ramp_W = rect(foot, ry - hw, px0, ry + hw);
  add(box(out_.platform_W, 0, hp), RoughKind::kPlatform);
  add(make_sloped(out_.ramp_W, 0, cfg_.ramp_kerb_m, hp, RiseAxis::kPlusX), RoughKind::kRamp);
  taken_.push_back(footprint_polygon(box(out_.platform_W, 0, hp)));
  taken_.push_back(footprint_polygon(box(out_.ramp_W, 0, hp)));
  // Over the kerb in one segment from 0.8 m before it to 0.5 m up the ramp
  // (the clearance check interpolates the ground along it), up to the head,
  // a loop 0.8 m inside the open edges, and back down.
  const double lx = foot - 0.8, lx0 = px0 + 0.8, lx1 = px1 - 0.8;
  const double ly0 = py0 + 0.8, ly1 = py1 - 0.8;
  const Vector3d lane(lx, split_y_, 0), before(lx, ry, 0);
  const Vector3d on_ramp(foot + 0.5, ry, cfg_.ramp_kerb_m + 0.5 * grade), head(px0, ry, hp);
  hall_visits_.push_back({lx,
                          {lane, before, on_ramp, head, {lx0, ry, hp}, {lx0, ly0, hp},
                           {lx1, ly0, hp}, {lx1, ly1, hp}, {lx0, ly1, hp}, {lx0, ry, hp}, head,
                           on_ramp, before, lane}});
}

void RoughPlan::route() {
  route_W_ = {lanes_W_.begin(), lanes_W_.begin() + 5};  // row 1 to the west end of the split lane
  std::sort(hall_visits_.begin(), hall_visits_.end(),
            [](const Visit& a, const Visit& b) { return a.lane_x < b.lane_x; });
  for (const Visit& v : hall_visits_) route_W_.insert(route_W_.end(), v.points_W.begin(), v.points_W.end());
  route_W_.push_back(lanes_W_[5]);
  route_W_.push_back(lanes_W_[6]);
  std::sort(north_visits_.begin(), north_visits_.end(),
            [](const Visit& a, const Visit& b) { return a.lane_x > b.lane_x; });
  for (const Visit& v : north_visits_) route_W_.insert(route_W_.end(), v.points_W.begin(), v.points_W.end());
  route_W_.push_back(lanes_W_[7]);
  std::vector<Vector3d> route;
  for (const Vector3d& p : route_W_)
    if (route.empty() || (p - route.back()).norm() > 1e-9) route.push_back(p);
  route_W_ = std::move(route);
}

void RoughPlan::slab_and_pits() {
  std::vector<AlignedBox2d> openings;
  for (const RoughHole& hole : out_.holes) openings.push_back(hole.opening_W);
  for (const AlignedBox2d& piece :
       subtract_rects(rect(0, 0, cfg_.size_x_m, cfg_.size_y_m), openings))
    add(box(piece, -0.3, 0.0), RoughKind::kSlab);
  // A closed pit under each hole: floor at pit_floor_z_m, sides up to the slab.
  const double floor_z = cfg_.pit_floor_z_m, side = 0.1;
  for (const AlignedBox2d& o : openings) {
    const Vector2d lo = o.min() - Vector2d(side, side), hi = o.max() + Vector2d(side, side);
    add(box(rect(lo.x(), lo.y(), hi.x(), hi.y()), floor_z - side, floor_z), RoughKind::kPit);
    add(box(rect(lo.x(), lo.y(), hi.x(), o.min().y()), floor_z, -0.3), RoughKind::kPit);
    add(box(rect(lo.x(), o.max().y(), hi.x(), hi.y()), floor_z, -0.3), RoughKind::kPit);
    add(box(rect(lo.x(), o.min().y(), o.min().x(), o.max().y()), floor_z, -0.3), RoughKind::kPit);
    add(box(rect(o.max().x(), o.min().y(), hi.x(), o.max().y()), floor_z, -0.3), RoughKind::kPit);
  }
}

void RoughPlan::regions() {
  const double z0 = cfg_.pit_floor_z_m - 0.5;
  const char* names[2][3] = {{"clutter_area", "step_area", "hole_area"},
                             {"west_area", "platform_area", "east_area"}};
  for (int row = 0; row < 2; ++row)
    for (int column = 0; column < 3; ++column)
      out_.world.regions.push_back(region(names[row][column], row_area(row, column), z0, h_));
  out_.world.regions.push_back(region("platform_top", out_.platform_W, z0, h_));
  out_.world.regions.push_back(region("ramp", out_.ramp_W, z0, h_));
}

RoughWorld RoughPlan::build() {
  out_.world.name = "rough";
  outer_walls();
  north_rooms();
  std::vector<double> turned = cfg_.turned_door_widths_m;
  rng_.shuffle(turned);
  turned_room(0, turned[0]);
  platform();
  turned_room(2, turned[1]);
  route();
  holes();
  clutter();
  steps_and_kerbs();
  poles_rails_walls();
  slab_and_pits();
  regions();
  GeneratedWorld& w = out_.world;
  w.route_W = route_W_;
  w.start_W = route_W_.front();
  w.start_yaw_deg = 0.0;
  w.bounds_W = Eigen::AlignedBox3d(Vector3d(-1.0, -1.0, cfg_.pit_floor_z_m - 0.5),
                                   Vector3d(cfg_.size_x_m + 1.0, cfg_.size_y_m + 1.0, h_ + 0.5));
  return std::move(out_);
}

}  // namespace rough

const char* to_string(RoughKind kind) {
  switch (kind) {
    case RoughKind::kWall: return "wall";
    case RoughKind::kRoomWall: return "room_wall";
    case RoughKind::kFreeWall: return "free_wall";
    case RoughKind::kClutter: return "clutter";
    case RoughKind::kStep: return "step";
    case RoughKind::kKerb: return "kerb";
    case RoughKind::kPlatform: return "platform";
    case RoughKind::kRamp: return "ramp";
    case RoughKind::kPole: return "pole";
    case RoughKind::kRail: return "rail";
    case RoughKind::kPit: return "pit";
    case RoughKind::kSlab: return "slab";
  }
  return "?";
}

RoughWorld generate_rough_world(uint64_t seed, const RoughConfig& config) {
  return rough::RoughPlan(seed, config).build();
}

GeneratedWorld generate_rough(uint64_t seed, const RoughConfig& config) {
  return generate_rough_world(seed, config).world;
}

}  // namespace oto::sim
