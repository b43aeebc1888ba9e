// Garage world: four full decks and a top deck over the central block. Every
// deck has the same plan: six east-west aisles between rows of parking bays,
// two north-south cross lanes at the ends, pillars on the row centre lines.
// Ramps replace the middle of a parking row and land in a free bay on the deck
// above, which has an opening over the whole ramp so the vehicle never meets
// the upper slab. The route sweeps each deck aisle by aisle, climbs, then
// drives back down all ramps.

#include <algorithm>
#include <cstdio>

#include "oto/sim/worldgen.hpp"

namespace oto::sim {
namespace {

using Eigen::AlignedBox2d;
using Eigen::Vector2d;
using Eigen::Vector3d;

// Plan constants (metres). Inner area 96 x 96 inside 0.3 m perimeter walls.
constexpr double kWall = 0.3;
constexpr double kSize = 96.6;
constexpr double kAisleY0 = 8.3;  // centre of the southmost aisle
constexpr double kPitch = 16.0;   // aisle to aisle
constexpr int kAisles = 6;
constexpr double kBayX0 = 8.3;  // first pillar column
constexpr double kBay = 8.0;    // pillar spacing along x
constexpr int kBays = 10;
constexpr double kWestLane = 4.15;   // centre of the west cross lane
constexpr double kEastLane = 92.45;  // centre of the east cross lane
constexpr double kLane = 1.5;        // route lanes either side of an aisle's centre
constexpr double kPillarHalf = 0.3;
const AlignedBox2d kBlock(Vector2d(24.3, 27.3), Vector2d(72.3, 69.3));  // top deck
constexpr double kBlockWestLane = 28.45, kBlockEastLane = 68.15;
constexpr int kFullDecks = 4;  // the route below is written for this ramp table

double aisle_y(int k) { return kAisleY0 + kPitch * k; }
double row_line_y(int r) { return aisle_y(r - 1) + 0.5 * kPitch; }  // rows 1..5

struct Ramp {
  int lower_deck;
  double foot_x, head_x, line_y;
  double sign() const { return head_x > foot_x ? 1.0 : -1.0; }
  double x_min() const { return std::min(foot_x, head_x); }
  double x_max() const { return std::max(foot_x, head_x); }
};

bool overlaps(const AlignedBox2d& a, const AlignedBox2d& b) {
  return a.min().x() < b.max().x() && b.min().x() < a.max().x() && a.min().y() < b.max().y() &&
         b.min().y() < a.max().y();
}

AlignedBox2d rect(double x0, double y0, double x1, double y1) {
  return AlignedBox2d(Vector2d(std::min(x0, x1), std::min(y0, y1)),
                      Vector2d(std::max(x0, x1), std::max(y0, y1)));
}

class GarageLayout {
 public:
  GarageLayout(const GarageConfig& config, Rng& rng) : cfg_(config), rng_(rng) {
    const double l = config.ramp_length_m;
    ramps_ = {{0, kBayX0, kBayX0 + l, row_line_y(1)},
              {1, kBayX0 + kBay * kBays, kBayX0 + kBay * kBays - l, row_line_y(5)},
              {2, kBayX0, kBayX0 + l, row_line_y(1)},
              {3, kBayX0, kBayX0 + l, row_line_y(3)}};
  }

  int decks() const { return kFullDecks + 1; }
  double deck_z(int k) const { return cfg_.deck_spacing_m * k; }
  bool is_top(int k) const { return k == kFullDecks; }
  AlignedBox2d extent(int k) const { return is_top(k) ? kBlock : rect(0, 0, kSize, kSize); }
  const std::vector<Ramp>& ramps() const { return ramps_; }

  void build(WorldBuilder& builder);
  std::vector<Vector3d> route() const;
  std::vector<WorldRegion> regions() const;

 private:
  double half_w() const { return 0.5 * cfg_.ramp_width_m; }
  double opening_half() const { return half_w() + 0.25; }  // wedge plus its rails
  AlignedBox2d opening(const Ramp& r) const {
    const AlignedBox2d full =
        rect(r.x_min(), r.line_y - opening_half(), r.x_max(), r.line_y + opening_half());
    return full.intersection(extent(r.lower_deck + 1));
  }
  AlignedBox2d strip_span(const Ramp& r, double x0, double x1) const {
    return rect(x0, r.line_y - 0.5 * kPitch + 3.0, x1, r.line_y + 0.5 * kPitch - 3.0);
  }
  std::vector<AlignedBox2d> keep_out(int k) const;
  void add_ramp(WorldBuilder& builder, const Ramp& r) const;
  void add_deck(WorldBuilder& builder, int k) const;
  void add_pillars(WorldBuilder& builder, int k) const;
  void add_row_barriers(WorldBuilder& builder, int k) const;
  void add_cars(WorldBuilder& builder, int k);
  void add_car(WorldBuilder& builder, double x, double y_back, double dir, double z);

  const GarageConfig& cfg_;
  Rng& rng_;
  std::vector<Ramp> ramps_;
};

// Areas of deck k where no car or pillar may stand: the ramp leaving it, the
// opening of the ramp arriving at it and the landing bay beyond that ramp.
std::vector<AlignedBox2d> GarageLayout::keep_out(int k) const {
  std::vector<AlignedBox2d> out;
  for (const Ramp& r : ramps_) {
    if (r.lower_deck == k) out.push_back(strip_span(r, r.x_min() - 0.4, r.x_max() + 0.4));
    if (r.lower_deck + 1 == k) {
      const AlignedBox2d o = opening(r);
      out.push_back(strip_span(r, o.min().x() - 0.4, o.max().x() + 0.4));
      out.push_back(strip_span(r, r.head_x - 0.4 * r.sign(), r.head_x + (kBay - 0.4) * r.sign()));
    }
  }
  return out;
}

void GarageLayout::add_ramp(WorldBuilder& builder, const Ramp& r) const {
  const double z0 = deck_z(r.lower_deck), z1 = deck_z(r.lower_deck + 1);
  const double rail = cfg_.rail_height_m, y = r.line_y, hw = half_w();
  const RiseAxis axis = r.sign() > 0 ? RiseAxis::kPlusX : RiseAxis::kMinusX;
  const double x0 = r.x_min(), x1 = r.x_max();
  // Solid wedge: flush with the lower deck at the foot, the upper at the head.
  builder.add(make_sloped(rect(x0, y - hw, x1, y + hw), z0, z0, z1, axis));
  for (double side : {-1.0, 1.0}) {
    const double inner = y + side * hw, outer = y + side * opening_half();
    builder.add(make_sloped(rect(x0, inner, x1, outer), z0, z0 + rail, z1 + rail, axis));
    // Rail on the upper deck along the opening, outside it.
    const AlignedBox2d o = opening(r);
    builder.add_box(rect(o.min().x(), outer, o.max().x(), outer + side * 0.25), z1, z1 + rail);
  }
  // Across the opening's foot end, if the upper deck reaches over the foot.
  if (extent(r.lower_deck + 1).contains(Vector2d(r.foot_x - 0.3 * r.sign(), y))) {
    builder.add_box(rect(r.foot_x - 0.25 * r.sign(), y - opening_half() - 0.25, r.foot_x,
                         y + opening_half() + 0.25),
                    z1, z1 + rail);
  }
}

void GarageLayout::add_deck(WorldBuilder& builder, int k) const {
  const double z = deck_z(k);
  const double thickness = k == 0 ? 0.3 : cfg_.slab_thickness_m;
  std::vector<AlignedBox2d> holes;
  for (const Ramp& r : ramps_)
    if (r.lower_deck + 1 == k) holes.push_back(opening(r));
  for (const AlignedBox2d& piece : subtract_rects(extent(k), holes))
    builder.add_box(piece, z - thickness, z);
  // Parapets around the deck edge, interrupted where an opening meets it.
  const AlignedBox2d e = extent(k);
  const double x0 = e.min().x(), y0 = e.min().y(), x1 = e.max().x(), y1 = e.max().y();
  for (const AlignedBox2d& side : {rect(x0, y0, x1, y0 + kWall), rect(x0, y1 - kWall, x1, y1),
                                   rect(x0, y0 + kWall, x0 + kWall, y1 - kWall),
                                   rect(x1 - kWall, y0 + kWall, x1, y1 - kWall)}) {
    for (const AlignedBox2d& piece : subtract_rects(side, holes))
      builder.add_box(piece, z, z + cfg_.parapet_height_m);
  }
}

void GarageLayout::add_pillars(WorldBuilder& builder, int k) const {
  if (is_top(k)) return;
  const double z0 = deck_z(k), z1 = deck_z(k + 1) - cfg_.slab_thickness_m;
  std::vector<AlignedBox2d> blocked = keep_out(k);
  for (const Ramp& r : ramps_)  // no slab to carry above an opening
    if (r.lower_deck + 1 == k + 1) blocked.push_back(opening(r));
  for (int row = 1; row < kAisles; ++row) {
    for (int i = 0; i <= kBays; ++i) {
      const Vector2d c(kBayX0 + kBay * i, row_line_y(row));
      const AlignedBox2d p(c - Vector2d::Constant(kPillarHalf),
                           c + Vector2d::Constant(kPillarHalf));
      if (!extent(k + 1).contains(p)) continue;
      if (std::any_of(blocked.begin(), blocked.end(),
                      [&p](const AlignedBox2d& b) { return overlaps(p, b); }))
        continue;
      builder.add_box(p, z0, z1);
    }
  }
}

// Low barrier along a double row's centre line, between the pillars: the
// rears of back-to-back cars touch it, so no hidden strip is left behind them.
void GarageLayout::add_row_barriers(WorldBuilder& builder, int k) const {
  std::vector<int> rows;
  if (is_top(k)) {
    rows = {3};
  } else {
    rows = {1, 2, 3, 4, 5};
  }
  const std::vector<AlignedBox2d> blocked = keep_out(k);
  for (int row : rows) {
    const double y = row_line_y(row);
    std::vector<AlignedBox2d> holes;
    for (const AlignedBox2d& b : blocked)
      if (b.min().y() < y && b.max().y() > y) holes.push_back(b);
    const double x0 = is_top(k) ? kBlockWestLane + 3.85 : kBayX0;
    const double x1 = is_top(k) ? kBlockEastLane - 3.85 : kBayX0 + kBay * kBays;
    for (const AlignedBox2d& piece :
         subtract_rects(rect(x0, y - kPillarHalf, x1, y + kPillarHalf), holes))
      builder.add_box(piece, deck_z(k), deck_z(k) + 1.0);
  }
}

// A car: body plus a narrower cabin; y_back is its rear edge, dir the way it faces.
void GarageLayout::add_car(WorldBuilder& builder, double x, double y_back, double dir, double z) {
  const double length = rng_.uniform(4.2, 4.6), width = rng_.uniform(1.7, 1.9);
  const double height = rng_.uniform(1.4, 1.9), body = 0.55 * height;
  const double y_front = y_back + dir * length;
  builder.add_box(rect(x - 0.5 * width, y_back, x + 0.5 * width, y_front), z, z + body);
  const double c0 = y_back + dir * 0.15 * length, c1 = y_back + dir * 0.7 * length;
  builder.add_box(rect(x - 0.5 * width + 0.1, c0, x + 0.5 * width - 0.1, c1), z + body, z + height);
}

void GarageLayout::add_cars(WorldBuilder& builder, int k) {
  const double z = deck_z(k);
  const std::vector<AlignedBox2d> blocked = keep_out(k);
  // Half rows: (rear edge y, direction the car extends). Rears touch the row
  // barriers or the walls, so no floor hides behind a car.
  std::vector<std::pair<double, double>> half_rows;
  if (is_top(k)) {
    half_rows = {{row_line_y(2) + 0.32, 1.0},
                 {row_line_y(3) - 0.32, -1.0},
                 {row_line_y(3) + 0.32, 1.0},
                 {row_line_y(4) - 0.32, -1.0}};
  } else {
    half_rows.emplace_back(kWall, 1.0);  // against the south wall
    for (int row = 1; row < kAisles; ++row) {
      half_rows.emplace_back(row_line_y(row) - 0.32, -1.0);
      half_rows.emplace_back(row_line_y(row) + 0.32, 1.0);
    }
    half_rows.emplace_back(kSize - kWall, -1.0);  // against the north wall
  }
  const double slot = (kBay - 2.0 * kPillarHalf) / 3.0;
  for (const auto& [y_back, dir] : half_rows) {
    for (int i = 0; i < kBays; ++i) {
      for (int s = 0; s < 3; ++s) {
        const double x = kBayX0 + kBay * i + kPillarHalf + slot * (s + 0.5);
        const AlignedBox2d spot = rect(x - 1.0, y_back, x + 1.0, y_back + dir * 4.6);
        const bool occupied = rng_.chance(cfg_.car_probability);
        if (!occupied || !extent(k).contains(spot.center())) continue;
        if (is_top(k) &&
            (spot.min().x() < kBlockWestLane + 3.8 || spot.max().x() > kBlockEastLane - 3.8))
          continue;
        if (std::any_of(blocked.begin(), blocked.end(),
                        [&spot](const AlignedBox2d& b) { return overlaps(spot, b); }))
          continue;
        add_car(builder, x, y_back, dir, z);
      }
    }
  }
}

void GarageLayout::build(WorldBuilder& builder) {
  for (int k = 0; k < decks(); ++k) add_deck(builder, k);
  for (const Ramp& r : ramps_) add_ramp(builder, r);
  for (int k = 0; k < decks(); ++k) add_pillars(builder, k);
  for (int k = 0; k < decks(); ++k) add_row_barriers(builder, k);
  for (int k = 0; k < decks(); ++k) add_cars(builder, k);
}

std::vector<Vector3d> GarageLayout::route() const {
  std::vector<Vector3d> out;
  auto go = [&](double x, double y, int k) {
    const Vector3d p(x, y, deck_z(k));
    if (out.empty() || !out.back().isApprox(p, 1e-12)) out.push_back(p);
  };
  // Both lanes of aisle a (kLane either side of its centre, so the car rows
  // are seen from near and far), leaving from and returning to the cross lane
  // at x_from; the lane nearer to where the vehicle is comes first.
  auto aisle_loop = [&](int k, int a, double x_from) {
    const double x_to = x_from == kWestLane ? kEastLane : kWestLane;
    const double lo = aisle_y(a) - kLane, hi = aisle_y(a) + kLane;
    const double here = out.empty() ? hi : out.back().y();
    const double first = std::abs(here - lo) <= std::abs(here - hi) ? lo : hi;
    const double second = first == lo ? hi : lo;
    go(x_from, first, k);
    go(x_to, first, k);
    go(x_to, second, k);
    go(x_from, second, k);
  };
  auto loops = [&](int k, int first, int last, double x_from) {
    for (int a = first;; a += first <= last ? 1 : -1) {
      aisle_loop(k, a, x_from);
      if (a == last) break;
    }
  };
  auto lane_of = [](const Ramp& r) { return r.sign() > 0 ? kWestLane : kEastLane; };
  auto landing_x = [](const Ramp& r) { return r.head_x + 4.0 * r.sign(); };
  auto climb = [&](const Ramp& r) {
    go(lane_of(r), r.line_y, r.lower_deck);
    go(r.foot_x, r.line_y, r.lower_deck);
    go(r.head_x, r.line_y, r.lower_deck + 1);
    go(landing_x(r), r.line_y, r.lower_deck + 1);
  };
  auto descend = [&](const Ramp& r) {
    go(landing_x(r), r.line_y, r.lower_deck + 1);
    go(r.head_x, r.line_y, r.lower_deck + 1);
    go(r.foot_x, r.line_y, r.lower_deck);
    go(lane_of(r), r.line_y, r.lower_deck);
  };
  const Ramp &r0 = ramps_[0], &r1 = ramps_[1], &r2 = ramps_[2], &r3 = ramps_[3];
  // Up: each deck is swept completely between its arriving and leaving ramp.
  loops(0, 5, 0, kWestLane);
  climb(r0);
  // From a landing: the arrival aisle's near lane to one end, the far lane back.
  auto landing_aisle = [&](int k, int a, double lane_from, double x_first) {
    const double x_last = x_first == kWestLane ? kEastLane : kWestLane;
    go(x_first, aisle_y(a) + lane_from, k);
    go(x_first, aisle_y(a) - lane_from, k);
    go(x_last, aisle_y(a) - lane_from, k);
  };
  go(landing_x(r0), aisle_y(0) + kLane, 1);
  landing_aisle(1, 0, kLane, kEastLane);
  loops(1, 1, 5, kWestLane);
  go(kEastLane, out.back().y(), 1);
  climb(r1);
  go(landing_x(r1), aisle_y(5) - kLane, 2);
  landing_aisle(2, 5, -kLane, kWestLane);
  loops(2, 4, 0, kEastLane);
  go(kWestLane, out.back().y(), 2);
  climb(r2);
  go(landing_x(r2), aisle_y(0) + kLane, 3);
  landing_aisle(3, 0, kLane, kEastLane);
  loops(3, 1, 5, kWestLane);
  climb(r3);
  const int top = kFullDecks;
  // Top deck: both aisles plus the open strips behind its outer car rows.
  const double north_strip = row_line_y(4) + 2.35, south_strip = row_line_y(2) - 2.35;
  go(landing_x(r3), aisle_y(3), top);
  go(kBlockWestLane, aisle_y(3), top);
  go(kBlockWestLane, north_strip, top);
  go(kBlockEastLane, north_strip, top);
  go(kBlockEastLane, south_strip, top);
  go(kBlockWestLane, south_strip, top);
  go(kBlockWestLane, aisle_y(2), top);
  go(landing_x(r3), aisle_y(2), top);
  // Down: the shortest lane path from each ramp's foot to the next ramp's head.
  descend(r3);
  go(kWestLane, aisle_y(1), 3);
  go(landing_x(r2), aisle_y(1), 3);
  descend(r2);
  go(kWestLane, aisle_y(4), 2);
  go(landing_x(r1), aisle_y(4), 2);
  descend(r1);
  go(kEastLane, aisle_y(1), 1);
  go(landing_x(r0), aisle_y(1), 1);
  descend(r0);
  return out;
}

std::vector<WorldRegion> GarageLayout::regions() const {
  std::vector<WorldRegion> out;
  char name[32];
  for (int k = 0; k < decks(); ++k) {
    const AlignedBox2d e = extent(k);
    const double h =
        is_top(k) ? cfg_.parapet_height_m : cfg_.deck_spacing_m - cfg_.slab_thickness_m;
    std::snprintf(name, sizeof(name), "deck_%d", k);
    out.push_back({name, Eigen::AlignedBox3d(Vector3d(e.min().x(), e.min().y(), deck_z(k)),
                                             Vector3d(e.max().x(), e.max().y(), deck_z(k) + h))});
  }
  for (size_t k = 0; k < ramps_.size(); ++k) {
    const Ramp& r = ramps_[k];
    std::snprintf(name, sizeof(name), "ramp_%zu", k);
    out.push_back({name, Eigen::AlignedBox3d(
                             Vector3d(r.x_min(), r.line_y - opening_half(), deck_z(r.lower_deck)),
                             Vector3d(r.x_max(), r.line_y + opening_half(),
                                      deck_z(r.lower_deck + 1) + cfg_.rail_height_m))});
  }
  return out;
}

}  // namespace

GeneratedWorld generate_garage(uint64_t seed, const GarageConfig& config) {
  Rng rng(seed);
  GarageLayout layout(config, rng);
  GeneratedWorld world;
  world.name = "garage";
  world.multi_level = true;
  layout.build(world.builder);
  world.route_W = split_reversals(world.builder.solids(), layout.route(), {});
  world.start_W = world.route_W.front();
  world.start_yaw_deg = 0.0;
  const double top = layout.deck_z(kFullDecks) + config.parapet_height_m;
  world.bounds_W = Eigen::AlignedBox3d(Vector3d(-1.0, -1.0, -0.5),
                                       Vector3d(kSize + 1.0, kSize + 1.0, top + 1.0));
  world.regions = layout.regions();
  return world;
}

}  // namespace oto::sim
