# Simulator core: config, world, ray casting, LiDAR, vehicle, ground truth, loop, output.
add_library(oto_sim
  src/yaml_util.cpp
  src/world.cpp
  src/raycaster.cpp
  src/lidar.cpp
  src/terrain.cpp
  src/vehicle.cpp
  src/ground_truth.cpp
  src/ground_truth_cache.cpp
  src/coverage.cpp
  src/regions.cpp
  src/route_file.cpp
  src/simulation.cpp
  src/run_config.cpp
  src/json_writer.cpp
  src/run_output.cpp
  src/scenario.cpp
)
target_include_directories(oto_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oto_sim PUBLIC oto_sim_mesh oto_core oto_nav Eigen3::Eigen Threads::Threads
  PRIVATE embree yaml-cpp oto_warnings)
