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
  src/route_driver.cpp
  src/simulation.cpp
  src/run_config.cpp
  src/json_writer.cpp
  src/run_output.cpp
  src/scenario.cpp
)
target_include_directories(oto_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oto_sim PUBLIC oto_sim_mesh oto_types Eigen3::Eigen Threads::Threads
  PRIVATE embree yaml-cpp oto_warnings)

# Where sim and planner meet: planner parameters from the run's YAML files.
add_library(oto_app_config apps/planner_config.cpp)
target_include_directories(oto_app_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps)
target_link_libraries(oto_app_config PUBLIC oto_sim oto_planner PRIVATE yaml-cpp oto_warnings)

add_executable(oto_explore apps/oto_explore.cpp)
target_link_libraries(oto_explore PRIVATE oto_app_config oto_sim oto_render oto_planner oto_warnings)

add_executable(oto_groundtruth apps/oto_groundtruth.cpp)
target_link_libraries(oto_groundtruth PRIVATE oto_sim oto_warnings)
