#include "oto/planners/sampling/volumetric_gain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace oto::planners::sampling {

namespace {

constexpr double kMaxRangeCells = 200.0;  // keeps offsets in int16 and the trie small
// Spacing of the rays at the range limit, in cells. At 1 every cell of the
// region is reached (tested against brute force); at 1.5 13 % are missed.
constexpr double kRaySpacingCells = 1.0;

using Offset = Eigen::Matrix<int16_t, 3, 1>;

// Cells a ray from the centre of cell (0, 0, 0) along unit d crosses within
// length_cells (3D DDA in cell units), the start cell excluded.
std::vector<Offset> trace(const Eigen::Vector3d& d, double length_cells) {
  std::vector<Offset> cells;
  std::array<int, 3> cell{0, 0, 0}, step{};
  std::array<double, 3> t_max{}, t_delta{};
  for (int a = 0; a < 3; ++a) {
    step[a] = d[a] > 0 ? 1 : (d[a] < 0 ? -1 : 0);
    t_delta[a] = step[a] != 0 ? 1.0 / std::abs(d[a]) : INFINITY;
    t_max[a] = step[a] != 0 ? 0.5 * t_delta[a]
                            : INFINITY;  // from a cell centre, half a cell to the next face
  }
  for (;;) {
    const int a =
        t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    if (t_max[a] > length_cells) return cells;
    cell[a] += step[a];
    t_max[a] += t_delta[a];
    cells.emplace_back(cell[0], cell[1], cell[2]);
  }
}

// A node of the ray trie while it is built: a cell and the cells that
// follow it on the rays through it.
struct RayNode {
  Offset offset;
  std::vector<uint32_t> children;
};

// Rays over the full turn and elevations in [-el_max, el_max], step_rad
// apart, traced length_cells from the centre of the sensor's cell and
// merged where they share their first cells. Node 0 is the sensor's cell.
std::vector<RayNode> cast_fan(double step_rad, double el_max, double length_cells) {
  const int n_az = static_cast<int>(std::ceil(2.0 * std::numbers::pi / step_rad));
  const int n_el = static_cast<int>(std::ceil(2.0 * el_max / step_rad)) + 1;
  std::vector<RayNode> nodes{{Offset::Zero(), {}}};
  for (int i = 0; i < n_az; ++i) {
    const double az = 2.0 * std::numbers::pi * i / n_az;
    for (int j = 0; j < n_el; ++j) {
      const double el = -el_max + 2.0 * el_max * j / (n_el - 1);
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el));
      uint32_t at = 0;
      for (const Offset& o : trace(d, length_cells)) {
        const auto& kids = nodes[at].children;
        const auto it = std::find_if(kids.begin(), kids.end(),
                                     [&](uint32_t c) { return nodes[c].offset == o; });
        if (it != kids.end()) {
          at = *it;
          continue;
        }
        nodes.push_back({o, {}});
        const auto id = static_cast<uint32_t>(nodes.size() - 1);
        nodes[at].children.push_back(id);
        at = id;
      }
    }
  }
  return nodes;
}

}  // namespace

void VolumetricGain::Config::validate() const {
  if (!(range_m > 0.0 && range_m <= 50.0))
    throw std::invalid_argument("range_m: must be in (0, 50]");
  if (!(min_range_m >= 0.0 && min_range_m < range_m))
    throw std::invalid_argument("min_range_m: must be in [0, range_m)");
  if (!(vertical_fov_half_deg > 0.0 && vertical_fov_half_deg <= 90.0))
    throw std::invalid_argument("vertical_fov_half_deg: must be in (0, 90]");
  if (!(sensor_height_m >= 0.0 && sensor_height_m <= 10.0))
    throw std::invalid_argument("sensor_height_m: must be in [0, 10]");
}

VolumetricGain::VolumetricGain(const perception::OccupancyMap& map, const Config& config)
    : map_(map), config_(config) {
  config_.validate();
  if (config_.range_m / map_.resolution_m() > kMaxRangeCells)
    throw std::invalid_argument("range_m: more than 200 cells at the map's resolution");
  tan_fov_ = std::tan(config_.vertical_fov_half_deg * std::numbers::pi / 180.0);
  build_trie();
}

void VolumetricGain::build_trie() {
  const double res = map_.resolution_m();
  // The fan reaches a step beyond the FoV so that cells on its edge are
  // crossed too.
  const double step = kRaySpacingCells * res / config_.range_m;
  const double fov = config_.vertical_fov_half_deg * std::numbers::pi / 180.0;
  const std::vector<RayNode> nodes = cast_fan(step, std::min(fov + step, 0.5 * std::numbers::pi),
                                              (config_.range_m + 0.5 * std::sqrt(3.0) * res) / res);
  // Slots of the distinct offsets, in a dense box around the sensor's cell.
  int kxy = 0, kz = 0;
  for (const RayNode& b : nodes) {
    kxy = std::max({kxy, std::abs(int{b.offset.x()}), std::abs(int{b.offset.y()})});
    kz = std::max(kz, std::abs(int{b.offset.z()}));
  }
  const int side = 2 * kxy + 1;
  reach_ = Eigen::Matrix<int64_t, 3, 1>(kxy, kxy, kz);
  seen_.assign(static_cast<size_t>(side) * side * (2 * kz + 1), 0);
  const auto& dims = map_.grid().dims();
  auto node = [&](const Offset& o) {
    const auto slot =
        static_cast<uint32_t>(((o.z() + kz) * side + (o.y() + kxy)) * side + (o.x() + kxy));
    return Node{o, 0, slot, (o.z() * dims.y() + o.y()) * dims.x() + o.x()};
  };
  // Pre-order, so that a hidden subtree is one jump.
  trie_.clear();
  trie_.reserve(nodes.size());
  struct Open {
    uint32_t ray_node, next_child, trie_index;
  };
  std::vector<Open> stack{{0, 0, 0}};
  trie_.push_back(node(nodes[0].offset));
  while (!stack.empty()) {
    const Open top = stack.back();
    if (top.next_child < nodes[top.ray_node].children.size()) {
      ++stack.back().next_child;
      const uint32_t child = nodes[top.ray_node].children[top.next_child];
      trie_.push_back(node(nodes[child].offset));
      stack.push_back({child, 0, static_cast<uint32_t>(trie_.size() - 1)});
    } else {
      trie_[top.trie_index].subtree_end = static_cast<uint32_t>(trie_.size());
      stack.pop_back();
    }
  }
}

template <class F>
void VolumetricGain::for_each_visible_unknown(const Eigen::Vector3d& eye_W, F&& f) const {
  const double res = map_.resolution_m();
  const auto& g = map_.grid();
  const auto eye = map_.local_W(eye_W);
  const Eigen::Vector3d eye_cell_W = map_.center_W(0) + eye.cast<double>() * res;
  const double r_max_sq = config_.range_m * config_.range_m;
  const double r_min_sq = config_.min_range_m * config_.min_range_m;
  if (++query_ == 0) {  // wrapped: clear the stamps once
    std::fill(seen_.begin(), seen_.end(), 0);
    query_ = 1;
  }
  // Every trie cell inside the map (the usual case): no bounds test per cell.
  const auto& dims = g.dims();
  const bool inside = (eye - reach_).minCoeff() >= 0 && (eye + reach_ - dims).maxCoeff() < 0;
  const auto eye_index =
      static_cast<int64_t>(inside ? g.index_of_local(eye.x(), eye.y(), eye.z()) : 0);
  for (uint32_t i = 1; i < trie_.size();) {
    const Node& n = trie_[i];
    size_t cell;
    if (inside) {
      cell = static_cast<size_t>(eye_index + n.delta);
    } else {
      const int64_t x = eye.x() + n.offset.x(), y = eye.y() + n.offset.y(),
                    z = eye.z() + n.offset.z();
      if (!g.contains_local(x, y, z)) {
        ++i;  // outside the map: neither seen nor hiding anything
        continue;
      }
      cell = g.index_of_local(x, y, z);
    }
    const perception::CellState s = map_.state(cell);
    if (s == perception::CellState::kOccupied) {
      i = n.subtree_end;  // everything further along these rays is hidden
      continue;
    }
    ++i;
    if (s != perception::CellState::kUnknown || seen_[n.slot] == query_) continue;
    if (!views_.empty() && views_[cell] == kGivenUp) continue;  // does not occlude either
    const Eigen::Vector3d d = eye_cell_W + n.offset.cast<double>() * res - eye_W;
    const double dist_sq = d.squaredNorm();
    if (dist_sq > r_max_sq || dist_sq < r_min_sq) continue;
    if (std::abs(d.z()) > tan_fov_ * d.head<2>().norm()) continue;
    seen_[n.slot] = query_;
    f(cell);
  }
}

size_t VolumetricGain::unknown_cells(const Eigen::Vector3d& eye_W) const {
  size_t n = 0;
  for_each_visible_unknown(eye_W, [&](size_t) { ++n; });
  return n;
}

double VolumetricGain::unknown_volume_m3(const Eigen::Vector3d& eye_W) const {
  const double res = map_.resolution_m();
  return static_cast<double>(unknown_cells(eye_W)) * res * res * res;
}

double VolumetricGain::region_volume_m3() const {
  const double r = config_.range_m, r0 = config_.min_range_m;
  return 4.0 / 3.0 * std::numbers::pi * (r * r * r - r0 * r0 * r0) *
         std::sin(config_.vertical_fov_half_deg * std::numbers::pi / 180.0);
}

void VolumetricGain::note_view(const Eigen::Vector3d& eye_W, int views) {
  if (views < 1 || views >= kGivenUp) throw std::invalid_argument("views: must be in [1, 254]");
  if (views_.empty()) views_.assign(map_.grid().size(), 0);
  for_each_visible_unknown(eye_W, [&](size_t c) {
    if (++views_[c] < views) return;
    views_[c] = kGivenUp;
    ++given_up_;
  });
}

std::vector<size_t> VolumetricGain::visible_unknown(const Eigen::Vector3d& eye_W) const {
  std::vector<size_t> cells;
  for_each_visible_unknown(eye_W, [&](size_t c) { cells.push_back(c); });
  return cells;
}

}  // namespace oto::planners::sampling
