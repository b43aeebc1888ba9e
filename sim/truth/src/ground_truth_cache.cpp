// On-disk cache of ground truth, keyed by mesh hash and parameters.

#include <cstring>
#include <fstream>
#include <unistd.h>

#include "oto/sim/errors.hpp"
#include "oto/sim/ground_truth.hpp"

namespace oto::sim {

namespace {

constexpr char kMagic[8] = {'O', 'T', 'O', 'G', 'T', '0', '0', '1'};

class Hasher {
 public:
  template <class T>
  void add(const T& value) {
    const auto* p = reinterpret_cast<const unsigned char*>(&value);
    for (size_t i = 0; i < sizeof(T); ++i) {
      h_ ^= p[i];
      h_ *= 1099511628211ull;
    }
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 1469598103934665603ull;
};

template <class T>
void put(std::ostream& out, const T& v) { out.write(reinterpret_cast<const char*>(&v), sizeof(T)); }
template <class T>
bool get(std::istream& in, T& v) { return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof(T))); }

void store(const GroundTruth& gt, uint64_t key, const std::filesystem::path& file) {
  std::filesystem::create_directories(file.parent_path());
  const auto tmp = file.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return;  // a cache that cannot be written is not an error
    out.write(kMagic, sizeof(kMagic));
    put(out, key);
    put(out, gt.grid.voxel_m());
    for (int a = 0; a < 3; ++a) put(out, gt.grid.first()[a]);
    for (int a = 0; a < 3; ++a) put(out, gt.grid.dims()[a]);
    out.write(reinterpret_cast<const char*>(gt.observable.data()), gt.observable.size());
    put(out, gt.ground_cell_m);
    put(out, static_cast<uint64_t>(gt.num_view_poses));
    put(out, static_cast<uint64_t>(gt.reachable_ground_W.size()));
    for (const auto& p : gt.reachable_ground_W) out.write(reinterpret_cast<const char*>(p.data()), 12);
    if (!out) {
      std::filesystem::remove(tmp);
      return;
    }
  }
  std::filesystem::rename(tmp, file);
}

bool load(const std::filesystem::path& file, uint64_t key, GroundTruth& gt) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  char magic[8];
  uint64_t stored_key = 0;
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0 || !get(in, stored_key) || stored_key != key)
    return false;
  double voxel = 0;
  Eigen::Matrix<int64_t, 3, 1> first, dims;
  if (!get(in, voxel)) return false;
  for (int a = 0; a < 3; ++a) if (!get(in, first[a])) return false;
  for (int a = 0; a < 3; ++a) if (!get(in, dims[a])) return false;
  if ((dims.array() <= 0).any() || dims.prod() > (int64_t{1} << 34)) return false;
  gt.grid = VoxelGrid(first, dims, voxel);
  gt.observable.resize(gt.grid.size());
  if (!in.read(reinterpret_cast<char*>(gt.observable.data()), gt.observable.size())) return false;
  uint64_t poses = 0, nodes = 0;
  if (!get(in, gt.ground_cell_m) || !get(in, poses) || !get(in, nodes) || nodes > (1ull << 32)) return false;
  gt.num_view_poses = poses;
  gt.reachable_ground_W.resize(nodes);
  for (auto& p : gt.reachable_ground_W)
    if (!in.read(reinterpret_cast<char*>(p.data()), 12)) return false;
  gt.num_observable = 0;
  for (uint8_t v : gt.observable) gt.num_observable += v;
  return true;
}

}  // namespace

uint64_t ground_truth_key(const GroundTruthInputs& in, const GroundTruthConfig& config) {
  Hasher h;
  h.add(uint32_t{2});  // bump when the algorithm changes (2: the footprint's body model)
  h.add(in.mesh_hash);
  for (int a = 0; a < 3; ++a) {
    h.add(in.start_W[a]);
    h.add(in.bounds_W.min()[a]);
    h.add(in.bounds_W.max()[a]);
  }
  h.add(config.voxel_m);
  h.add(config.ground_cell_m);
  h.add(config.pose_spacing_m);
  const LidarConfig& l = in.lidar->config();
  h.add(l.channels);
  h.add(l.vertical_min_deg);
  h.add(l.vertical_max_deg);
  h.add(l.azimuth_samples);
  h.add(l.min_range_m);
  h.add(l.max_range_m);
  h.add(l.sensor_height_m);
  const BodyConfig& b = in.terrain->config();
  h.add(b.footprint_radius_m);
  h.add(b.height_m);
  h.add(b.max_step_m);
  h.add(b.max_slope_deg);
  return h.value();
}

GroundTruth ground_truth_cached(const GroundTruthInputs& in, const GroundTruthConfig& config,
                                const std::filesystem::path& cache_dir, const GroundTruthProgress& progress) {
  if (cache_dir.empty()) return compute_ground_truth(in, config, progress);
  const uint64_t key = ground_truth_key(in, config);
  char name[40];
  std::snprintf(name, sizeof(name), "gt-%016llx.bin", static_cast<unsigned long long>(key));
  const auto file = cache_dir / name;
  GroundTruth gt;
  if (load(file, key, gt)) {
    gt.from_cache = true;
    return gt;
  }
  gt = compute_ground_truth(in, config, progress);
  try {
    store(gt, key, file);
  } catch (const std::filesystem::filesystem_error&) {
    // Read-only or full cache directory: carry on without caching.
  }
  return gt;
}

}  // namespace oto::sim
