#include "oto/perception/occupancy_map.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dense_cursor.hpp"

namespace oto::perception {

// The key sets of one insertion, kept across calls so a scan allocates
// nothing. stamp holds (generation << 3) | flags per dense grid cell; a
// stale generation means no flag is set. Only cells inside the bounds are
// kept; endpoints outside them (de-duplicated by key) still cast their rays.
struct OccupancyMap::InsertScratch {
  static constexpr uint32_t kEndpoint = 1, kFree = 2, kOccupied = 4;
  std::vector<uint32_t> stamp;
  uint32_t generation = 0;
  std::vector<octomap::point3d> endpoints;
  std::vector<octomap::OcTreeKey> outside_endpoints;
  std::vector<size_t> free, occupied;  // dense indices
  std::vector<size_t> touched;  // cells whose node is new or changed occupancy
};

namespace {

constexpr float kNoNode = std::numeric_limits<float>::quiet_NaN();

// Lexicographic order of keys, as one comparison of packed 48-bit integers
// (a function object, so that std::sort inlines it).
struct KeyLess {
  static uint64_t packed(const octomap::OcTreeKey& k) {
    return (uint64_t{k[0]} << 32) | (uint64_t{k[1]} << 16) | uint64_t{k[2]};
  }
  bool operator()(const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) const { return packed(a) < packed(b); }
};

// Where OctoMap keys fall in the dense grid: local = key - offset, per axis.
struct DenseFrame {
  int64_t offset[3], dims[3], stride[3];
};

// The keys OcTreeBaseImpl::computeRayKeys(origin, end, ray) of OctoMap 1.9
// puts in `ray`, in the same order, handed to f as dense grid indices (keys
// outside the grid are skipped): the cells the segment crosses from origin's
// up to the one before end's (none if both share a cell), by the same 3D DDA
// with the same float and double arithmetic. The dense index and the
// in-grid test follow the walk one axis step at a time, which is cheaper than
// converting each key. False, with no cell, if an end is outside the tree's
// key range.
template <class F>
bool for_each_ray_cell(const octomap::OcTree& tree, const DenseFrame& frame, const octomap::point3d& origin,
                       const octomap::point3d& end, F&& f) {
  octomap::OcTreeKey key, key_end;
  if (!tree.coordToKeyChecked(origin, key) || !tree.coordToKeyChecked(end, key_end)) return false;
  if (key == key_end) return true;
  int64_t local[3];
  for (int i = 0; i < 3; ++i) local[i] = int64_t{key[i]} - frame.offset[i];
  detail::DenseCursor cell(local, frame.dims);
  if (cell.inside()) f(cell.index());
  octomap::point3d direction = end - origin;
  const auto length = static_cast<float>(direction.norm());
  direction /= length;
  const double res = tree.getResolution();
  int step[3];
  double t_max[3], t_delta[3];
  for (int i = 0; i < 3; ++i) {
    step[i] = direction(i) > 0.0 ? 1 : (direction(i) < 0.0 ? -1 : 0);
    if (step[i] == 0) {
      t_max[i] = t_delta[i] = std::numeric_limits<double>::max();
      continue;
    }
    double border = tree.keyToCoord(key[i]);  // voxel centre, then its face in the step direction
    border += static_cast<float>(step[i] * res * 0.5);
    t_max[i] = (border - origin(i)) / direction(i);
    t_delta[i] = res / std::fabs(direction(i));
  }
  auto argmin = [&t_max] {
    return t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
  };
  int dim = argmin();
  for (;;) {
    key[dim] = static_cast<octomap::key_type>(key[dim] + step[dim]);
    t_max[dim] += t_delta[dim];
    if (key == key_end) return true;
    cell.step(dim, step[dim]);
    dim = argmin();  // t_max[dim] is also the minimum the next line tests
    // Past the segment's length without reaching end's cell (rounding).
    if (t_max[dim] > length) return true;
    if (cell.inside()) f(cell.index());
  }
}

void sort_unique(std::vector<octomap::OcTreeKey>& keys) {
  std::sort(keys.begin(), keys.end(), KeyLess{});
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
}

}  // namespace

void OccupancyMap::Config::validate() const {
  if (!(resolution_m >= 0.05 && resolution_m <= 5.0))
    throw std::invalid_argument("resolution_m: must be in [0.05, 5]");
  if (!(std::abs(z_shift_m) <= resolution_m)) throw std::invalid_argument("z_shift_m: must be within one resolution");
  if (!(max_range_m > 0.0)) throw std::invalid_argument("max_range_m: must be > 0");
  if (!(prob_hit > 0.5 && prob_hit < 1.0)) throw std::invalid_argument("prob_hit: must be in (0.5, 1)");
  if (!(prob_miss > 0.0 && prob_miss < 0.5)) throw std::invalid_argument("prob_miss: must be in (0, 0.5)");
  if (extent_step_back_returns < 0 || extent_step_back_returns > 15)
    throw std::invalid_argument("extent_step_back_returns: must be in [0, 15]");
  if (bounds_W.isEmpty() || (bounds_W.sizes().array() <= 0).any())
    throw std::invalid_argument("bounds_W: must be a non-empty box");
  const Eigen::Vector3d cells = bounds_W.sizes() / resolution_m;
  if (cells.prod() > 4e8) throw std::invalid_argument("bounds_W: dense grid would exceed 4e8 cells");
  // Rays (up to max range beyond the bounds) stay clear of OctoMap's 16-bit
  // key range edge, where its keys wrap and the dense ray walk would not.
  const double reach = std::max(bounds_W.min().cwiseAbs().maxCoeff(), bounds_W.max().cwiseAbs().maxCoeff()) +
                       max_range_m + 4.0 * resolution_m;
  if (!(reach < 32000.0 * resolution_m))
    throw std::invalid_argument("bounds_W: must lie within 32000 x resolution_m - max_range_m of the origin");
}

double OccupancyMap::z_shift_for_ground(double ground_z_W, double resolution_m) {
  const double frac = ground_z_W / resolution_m - std::floor(ground_z_W / resolution_m);
  return (0.5 - frac) * resolution_m;
}

OccupancyMap::Config OccupancyMap::for_start(const Config& config, double ground_z_W) {
  config.validate();
  Config c = config;
  c.z_shift_m = z_shift_for_ground(ground_z_W, c.resolution_m);
  return c;
}

const std::vector<size_t>& OccupancyMap::insert_from_vehicle(const Scan& scan, double sensor_height_m,
                                                             double footprint_radius_m, double body_height_m) {
  mark_footprint(scan.origin_W - Eigen::Vector3d(0, 0, sensor_height_m), footprint_radius_m, body_height_m);
  return insert(scan);
}

OccupancyMap::OccupancyMap(const Config& config)
    : config_(config), shift_M_W_(0.0, 0.0, config.z_shift_m) {
  config_.validate();
  keys_ = std::make_unique<octomap::OcTree>(config_.resolution_m);
  keys_->setProbHit(config_.prob_hit);
  keys_->setProbMiss(config_.prob_miss);
  grid_ = VoxelGrid(Eigen::AlignedBox3d(config_.bounds_W.min() + shift_M_W_, config_.bounds_W.max() + shift_M_W_),
                    config_.resolution_m);
  cells_.assign(grid_.size(), static_cast<uint8_t>(CellState::kUnknown));
  hit_.assign(grid_.size(), 0);
  hit_offset_.assign(grid_.size(), {128, 128, 128});
  hit_extent_.assign(grid_.size(), {255, 0, 255, 0});
  if (config_.extent_step_back_returns > 0) extent_votes_.assign(grid_.size(), 0);
  log_odds_.assign(grid_.size(), kNoNode);
  scratch_ = std::make_unique<InsertScratch>();
  scratch_->stamp.assign(grid_.size(), 0);
}

Eigen::Vector3d OccupancyMap::surface_W(size_t index) const {
  const auto& o = hit_offset_[index];
  const Eigen::Vector3d frac(o[0] / 255.0 - 0.5, o[1] / 255.0 - 0.5, o[2] / 255.0 - 0.5);
  return center_W(index) + frac * config_.resolution_m;
}

Eigen::AlignedBox2d OccupancyMap::hits_extent_W(size_t index) const {
  const auto& e = hit_extent_[index];
  if (e[0] > e[1]) {
    const Eigen::Vector2d p = surface_W(index).head<2>();
    return Eigen::AlignedBox2d(p, p);
  }
  const Eigen::Vector2d low = center_W(index).head<2>() - 0.5 * config_.resolution_m * Eigen::Vector2d::Ones();
  const double unit = config_.resolution_m / 255.0;
  return Eigen::AlignedBox2d(low + unit * Eigen::Vector2d(e[0], e[2]), low + unit * Eigen::Vector2d(e[1], e[3]));
}

bool OccupancyMap::track_extent(size_t index, uint8_t ux, uint8_t uy) {
  auto& e = hit_extent_[index];
  if (e[0] > e[1] || config_.extent_step_back_returns == 0) {
    if (e[0] <= e[1] && ux >= e[0] && ux <= e[1] && uy >= e[2] && uy <= e[3]) return false;
    e = {std::min(e[0], ux), std::max(e[1], ux), std::min(e[2], uy), std::max(e[3], uy)};
    return true;
  }
  // Edge k of the extent: e[k], the low (k even) or high edge of its axis.
  const int band = static_cast<int>(std::lround(0.03 / config_.resolution_m * 255.0));
  uint16_t& votes = extent_votes_[index];
  bool changed = false;
  for (int k = 0; k < 4; ++k) {
    const int u = k < 2 ? ux : uy;
    const bool high = k % 2 == 1;
    const int beyond = high ? u - e[k] : e[k] - u;  // > 0: the return lies outside the edge
    const int shift = 4 * k;
    int count = (votes >> shift) & 0xF;
    if (beyond > 0) {
      const int step = std::max(1, beyond / 4);
      e[k] = static_cast<uint8_t>(high ? e[k] + step : e[k] - step);
      count = 0;
      changed = true;
    } else if (beyond >= -band && ++count >= config_.extent_step_back_returns) {
      // Back by one unit, never past the opposite edge.
      const int other = e[k ^ 1];
      if (high ? e[k] > other : e[k] < other) {
        e[k] = static_cast<uint8_t>(high ? e[k] - 1 : e[k] + 1);
        changed = true;
      }
      count = 0;
    }
    votes = static_cast<uint16_t>((votes & ~(0xF << shift)) | (count << shift));
  }
  return changed;
}

OccupancyMap::~OccupancyMap() = default;

void OccupancyMap::mark_footprint(const Eigen::Vector3d& base_W, double radius_m, double height_m) {
  const auto c = local_W(base_W);
  const auto r = static_cast<int64_t>(std::ceil(radius_m / config_.resolution_m));
  const auto h = static_cast<int64_t>(std::ceil(height_m / config_.resolution_m));
  for (int64_t dy = -r; dy <= r; ++dy)
    for (int64_t dx = -r; dx <= r; ++dx) {
      if ((dx * dx + dy * dy) * config_.resolution_m * config_.resolution_m > radius_m * radius_m) continue;
      for (int64_t dz = 0; dz <= h; ++dz) {
        if (!grid_.contains_local(c.x() + dx, c.y() + dy, c.z() + dz)) continue;
        const size_t idx = grid_.index_of_local(c.x() + dx, c.y() + dy, c.z() + dz);
        if (cells_[idx] != static_cast<uint8_t>(CellState::kUnknown)) continue;
        cells_[idx] = static_cast<uint8_t>(dz == 0 ? CellState::kOccupied : CellState::kFree);
        if (dz == 0) hit_[idx] = 1;
        ++known_;
        pending_.push_back(idx);
        if (dz == 0) pending_occupancy_.push_back(idx);
      }
    }
}

const std::vector<size_t>& OccupancyMap::insert(const Scan& scan) {
  octomap::Pointcloud cloud;
  cloud.reserve(scan.points_W.size() + scan.no_return_dirs_W.size());
  const Eigen::Vector3f shift = shift_M_W_.cast<float>();
  for (const auto& p_W : scan.points_W) {
    const Eigen::Vector3f p = p_W + shift;
    cloud.push_back(p.x(), p.y(), p.z());
  }
  // A no-return ray clears space up to max range: OctoMap inserts points
  // beyond maxrange as free-only rays truncated at maxrange.
  const Eigen::Vector3f o = (scan.origin_W + shift_M_W_).cast<float>();
  const auto beyond = static_cast<float>(config_.max_range_m + 2.0 * config_.resolution_m);
  for (const auto& d : scan.no_return_dirs_W) {
    const Eigen::Vector3f p = o + d * beyond;
    cloud.push_back(p.x(), p.y(), p.z());
  }
  const octomap::point3d origin(o.x(), o.y(), o.z());
  fuse(cloud, origin);

  // Mirror the changes into the dense grid; report only real state changes
  // (a touched cell may keep its state: a sticky hit, or a footprint cell).
  changed_.swap(pending_);
  pending_.clear();
  occupancy_changed_.swap(pending_occupancy_);
  pending_occupancy_.clear();
  surface_changed_.clear();
  constexpr auto kOccupied = static_cast<uint8_t>(CellState::kOccupied);
  auto set = [&](size_t idx, CellState now) {
    uint8_t& cell = cells_[idx];
    if (cell == static_cast<uint8_t>(now)) return;
    if (cell == static_cast<uint8_t>(CellState::kUnknown)) ++known_;
    if (cell == kOccupied || now == CellState::kOccupied) occupancy_changed_.push_back(idx);
    cell = static_cast<uint8_t>(now);
    changed_.push_back(idx);
  };
  extent_changed_.clear();
  for (const auto& p_W : scan.points_W) {
    const auto idx = index_W(p_W.cast<double>());
    if (!idx) continue;
    const Eigen::Vector3d frac = (p_W.cast<double>() - center_W(*idx)) / config_.resolution_m;
    const auto unit = [&](int a) { return static_cast<uint8_t>(std::lround(std::clamp(frac[a] + 0.5, 0.0, 1.0) * 255.0)); };
    // Reported only for cells that stay occupied (a new one is a state change).
    const bool had_extent = hit_extent_[*idx][0] <= hit_extent_[*idx][1];
    if (track_extent(*idx, unit(0), unit(1)) && cells_[*idx] == kOccupied && had_extent)
      extent_changed_.push_back(*idx);
    if (hit_[*idx]) continue;
    hit_[*idx] = 1;
    for (int a = 0; a < 3; ++a) hit_offset_[*idx][a] = unit(a);
    if (cells_[*idx] == static_cast<uint8_t>(CellState::kOccupied)) surface_changed_.push_back(*idx);
    set(*idx, CellState::kOccupied);
  }
  const float occupied_log_odds = keys_->getOccupancyThresLog();
  for (size_t idx : scratch_->touched) {
    if (hit_[idx]) continue;
    set(idx, log_odds_[idx] >= occupied_log_odds ? CellState::kOccupied : CellState::kFree);
  }
  return changed_;
}

bool OccupancyMap::update_leaf(float& log_odds, bool hit) const {
  const float update = hit ? keys_->getProbHitLog() : keys_->getProbMissLog();
  const float clamp_min = keys_->getClampingThresMinLog(), clamp_max = keys_->getClampingThresMaxLog();
  const float occupied = keys_->getOccupancyThresLog();
  const bool is_new = std::isnan(log_odds);
  // updateNode's early abort: a leaf at the clamping bound in the update's direction.
  if (!is_new && ((update >= 0 && log_odds >= clamp_max) || (update <= 0 && log_odds <= clamp_min)))
    return false;
  const bool occupied_before = !is_new && log_odds >= occupied;
  float v = (is_new ? 0.0f : log_odds) + update;  // a new OcTreeNode starts at log-odds 0
  if (v < clamp_min)
    v = clamp_min;
  else if (v > clamp_max)
    v = clamp_max;
  log_odds = v;
  return is_new || occupied_before != (v >= occupied);
}

// Equivalent to OcTree::insertPointCloud(cloud, origin, max_range_m,
// lazy_eval=false, discretize=true) of OctoMap 1.9 (no bounding box set):
// the endpoints are de-duplicated by key and replaced by their voxel centres;
// a centre within max range adds its ray's keys to the free set and its own
// key to the occupied set, one beyond adds the keys of the ray truncated at
// max range to the free set only; occupied wins over free; every free key is
// then updated as a miss and every occupied key as a hit, once each; except
// that keys outside the bounds are dropped (their rays are still cast). The
// sets are kept as flags over the dense grid instead of hash sets.
void OccupancyMap::fuse(const octomap::Pointcloud& cloud, const octomap::point3d& origin) {
  InsertScratch& s = *scratch_;
  if (++s.generation >= (1u << 29)) {
    std::fill(s.stamp.begin(), s.stamp.end(), 0);
    s.generation = 1;
  }
  const uint32_t tag = s.generation << 3;
  const octomap::key_type key_zero = keys_->coordToKey(0.0);
  const Eigen::Matrix<int64_t, 3, 1> first = grid_.first();
  const Eigen::Matrix<int64_t, 3, 1> dims = grid_.dims();
  DenseFrame frame;
  for (int a = 0; a < 3; ++a) {
    frame.offset[a] = int64_t{key_zero} + first[a];
    frame.dims[a] = dims[a];
  }
  frame.stride[0] = 1;
  frame.stride[1] = dims.x();
  frame.stride[2] = dims.x() * dims.y();
  // Dense index of a key, or -1 outside the grid.
  auto dense = [&frame](const octomap::OcTreeKey& k) -> int64_t {
    int64_t index = 0;
    for (int a = 0; a < 3; ++a) {
      const int64_t l = int64_t{k[a]} - frame.offset[a];
      if (l < 0 || l >= frame.dims[a]) return -1;
      index += l * frame.stride[a];
    }
    return index;
  };
  // Sets the flag; true if it was not set yet in this generation.
  auto mark = [&](int64_t i, uint32_t flag) {
    uint32_t& v = s.stamp[static_cast<size_t>(i)];
    if ((v & ~7u) != tag) v = tag;
    if (v & flag) return false;
    v |= flag;
    return true;
  };
  auto add = [&](const octomap::OcTreeKey& k, uint32_t flag, std::vector<size_t>& set) {
    const int64_t i = dense(k);
    if (i >= 0 && mark(i, flag)) set.push_back(static_cast<size_t>(i));
  };
  auto add_free = [&](int64_t i) {
    if (mark(i, InsertScratch::kFree)) s.free.push_back(static_cast<size_t>(i));
  };

  // Discretize: one endpoint per key, at the key's voxel centre.
  s.endpoints.clear();
  s.outside_endpoints.clear();
  for (size_t i = 0; i < cloud.size(); ++i) {
    const octomap::OcTreeKey k = keys_->coordToKey(cloud[i]);
    const int64_t d = dense(k);
    if (d < 0)
      s.outside_endpoints.push_back(k);
    else if (mark(d, InsertScratch::kEndpoint))
      s.endpoints.push_back(keys_->keyToCoord(k));
  }
  sort_unique(s.outside_endpoints);
  for (const auto& k : s.outside_endpoints) s.endpoints.push_back(keys_->keyToCoord(k));

  // Ray casting into the free and occupied sets.
  const double maxrange = config_.max_range_m;
  s.free.clear();
  s.occupied.clear();
  for (const octomap::point3d& p : s.endpoints) {
    if (maxrange < 0.0 || (p - origin).norm() <= maxrange) {
      for_each_ray_cell(*keys_, frame, origin, p, add_free);
      octomap::OcTreeKey key;
      if (keys_->coordToKeyChecked(p, key)) add(key, InsertScratch::kOccupied, s.occupied);
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      const octomap::point3d end = origin + direction * static_cast<float>(maxrange);
      for_each_ray_cell(*keys_, frame, origin, end, add_free);
    }
  }

  // Occupied wins over free. Each cell is updated once and the two sets are
  // disjoint, so neither the log-odds nor the set of touched cells depends
  // on the order of the updates.
  s.touched.clear();
  for (size_t i : s.free)
    if (!(s.stamp[i] & InsertScratch::kOccupied) && update_leaf(log_odds_[i], false)) s.touched.push_back(i);
  for (size_t i : s.occupied)
    if (update_leaf(log_odds_[i], true)) s.touched.push_back(i);
}

CellState OccupancyMap::state(const Eigen::Vector3d& p_W) const {
  const auto idx = index_W(p_W);
  return idx ? static_cast<CellState>(cells_[*idx]) : CellState::kUnknown;
}

std::unique_ptr<octomap::OcTree> OccupancyMap::to_octree() const {
  auto tree = std::make_unique<octomap::OcTree>(config_.resolution_m);
  tree->setProbHit(config_.prob_hit);
  tree->setProbMiss(config_.prob_miss);
  // Setting leaves without lazy evaluation prunes as OctoMap's insertion
  // does: a node goes as soon as its eight children are equal leaves.
  const octomap::key_type key_zero = keys_->coordToKey(0.0);
  const Eigen::Matrix<int64_t, 3, 1> first = grid_.first();
  for (size_t i = 0; i < log_odds_.size(); ++i) {
    if (std::isnan(log_odds_[i])) continue;
    const auto local = grid_.local(i);
    octomap::OcTreeKey key;
    for (int a = 0; a < 3; ++a) key[a] = static_cast<octomap::key_type>(local[a] + first[a] + key_zero);
    tree->setNodeValue(key, log_odds_[i], false);
  }
  return tree;
}

void OccupancyMap::save(const std::string& path) const {
  if (!to_octree()->writeBinaryConst(path)) throw std::runtime_error(path + ": cannot write OctoMap file");
}

}  // namespace oto::perception
