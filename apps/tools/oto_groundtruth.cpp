// oto_groundtruth: computes (or loads from cache) a world's ground truth and
// prints its size as JSON: triangles, mesh size, reachable ground area,
// observable surface voxels.
//
//   oto_groundtruth --world worlds/maze.yaml [--config FILE.yaml]... [--cache-dir DIR]

#include <cstdio>
#include <iostream>

#include "oto/apps/app_common.hpp"
#include "oto/sim/errors.hpp"
#include "oto/sim/json_writer.hpp"
#include "oto/sim/scenario.hpp"

namespace {

using namespace oto;

const char* kUsage = "usage: oto_groundtruth --world FILE.yaml [--config FILE.yaml]... [--cache-dir DIR]\n";

int run(int argc, char** argv) {
  std::filesystem::path world, cache = apps::default_cache_dir();
  std::vector<std::filesystem::path> configs;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw apps::UsageError(flag + ": missing value");
      return argv[++i];
    };
    if (flag == "--world") world = value();
    else if (flag == "--config") configs.emplace_back(value());
    else if (flag == "--cache-dir") cache = value();
    else throw apps::UsageError("unknown argument '" + flag + "'");
  }
  if (world.empty()) throw apps::UsageError("--world is required");
  sim::Scenario scenario(world, sim::load_run_config(configs));
  const sim::GroundTruth& gt = scenario.ground_truth(cache);
  const Eigen::Vector3f size = scenario.mesh().bounds().sizes();
  const double voxel = gt.grid.voxel_m();
  sim::JsonObject j;
  j.add("world", scenario.spec().name)
      .add("triangles", static_cast<uint64_t>(scenario.mesh().num_triangles()))
      .add("size_x_m", static_cast<double>(size.x()), 2)
      .add("size_y_m", static_cast<double>(size.y()), 2)
      .add("size_z_m", static_cast<double>(size.z()), 2)
      .add("reachable_area_m2", gt.reachable_area_m2(), 2)
      .add("observable_voxels", static_cast<uint64_t>(gt.num_observable))
      .add("observable_area_proxy_m2", gt.num_observable * voxel * voxel, 1)
      .add("view_poses", static_cast<uint64_t>(gt.num_view_poses))
      .add_bool("from_cache", gt.from_cache)
      .add("compute_s", gt.compute_seconds, 2);
  std::cout << j.str() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return apps::guarded_main<sim::InputError>("oto_groundtruth", kUsage, [&] { return run(argc, argv); });
}
