// oto_groundtruth: computes (or loads from cache) a world's ground truth and
// prints its size as JSON: triangles, mesh size, reachable ground area,
// observable surface voxels.
//
//   oto_groundtruth --world worlds/maze.yaml [--config FILE.yaml]... [--cache-dir DIR]

#include <cstdio>
#include <iostream>

#include "oto/apps/app_common.hpp"
#include "oto/apps/cli.hpp"
#include "oto/apps/world_arg.hpp"
#include "oto/sim/errors.hpp"
#include "oto/json/writer.hpp"
#include "oto/sim/scenario.hpp"

namespace {

using namespace oto;

int run(int argc, char** argv) {
  std::string world;
  std::filesystem::path cache = apps::default_cache_dir();
  std::vector<std::filesystem::path> configs;
  auto app = apps::make_command_line("oto_groundtruth",
                                     "Computes (or loads from the cache) a world's ground truth and prints its size "
                                     "as JSON.");
  app->add_option("--world", world, "The world: a world YAML file, or the name of one in worlds/")
      ->type_name("FILE.yaml|NAME")->required();
  apps::add_config_option(*app, configs);
  apps::add_cache_dir_option(*app, cache);
  if (const auto rc = apps::parse_command_line(*app, argc, argv)) return *rc;
  sim::Scenario scenario(apps::world_file(world, apps::default_worlds_dir(OTO_SOURCE_DIR), "--world"),
                         sim::load_run_config(configs));
  const sim::GroundTruth& gt = scenario.ground_truth(cache);
  const Eigen::Vector3f size = scenario.mesh().bounds().sizes();
  const double voxel = gt.grid.voxel_m();
  json::Object j;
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
  return apps::guarded_main<sim::InputError>("oto_groundtruth", [&] { return run(argc, argv); });
}
