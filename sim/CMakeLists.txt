# The simulator: the true world and its judge. One folder per module, each a
# CMake target (headers under oto/sim/, namespace oto::sim). The programs in
# apps/ are where the simulator and the robot's software meet.

# World files: meshes (assimp), world specs (YAML), errors that name the file
# and key; trajectory samples.
add_library(oto_sim_world world/src/mesh.cpp world/src/world.cpp world/src/yaml_util.cpp)
target_include_directories(oto_sim_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/world/include)
target_link_libraries(oto_sim_world PUBLIC oto_core Eigen3::Eigen yaml-cpp PRIVATE assimp::assimp oto_warnings)

# The sensor: Embree ray casting against the mesh and the LiDAR model.
add_library(oto_sim_sensor sensor/src/raycaster.cpp sensor/src/lidar.cpp)
target_include_directories(oto_sim_sensor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sensor/include)
target_link_libraries(oto_sim_sensor PUBLIC oto_sim_world PRIVATE embree oto_warnings)

# The body: where it can stand on the true surface, and the vehicle that
# takes velocity commands (the robot's software: robot.hpp).
add_library(oto_sim_vehicle vehicle/src/terrain.cpp vehicle/src/vehicle.cpp)
target_include_directories(oto_sim_vehicle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/include)
target_link_libraries(oto_sim_vehicle PUBLIC oto_sim_sensor PRIVATE oto_warnings)

# The judge: reachable ground, observable surface, coverage, regions.
add_library(oto_sim_truth
  truth/src/ground_truth.cpp
  truth/src/ground_truth_cache.cpp
  truth/src/reachable_ground.cpp
  truth/src/coverage.cpp
  truth/src/regions.cpp
)
target_include_directories(oto_sim_truth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/truth/include)
target_link_libraries(oto_sim_truth PUBLIC oto_sim_vehicle Threads::Threads PRIVATE oto_warnings)

# A run: the loop on the sim clock, the run's configuration, the scenario and
# the output folder. (The follower's keys are read here from the vehicle
# section, hence nav.)
add_library(oto_sim
  run/src/simulation.cpp
  run/src/run_config.cpp
  run/src/scenario.cpp
  run/src/run_output.cpp
  run/src/route_file.cpp
)
target_include_directories(oto_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/run/include)
target_link_libraries(oto_sim PUBLIC oto_sim_truth oto_nav oto_json PRIVATE yaml-cpp oto_warnings)

# Deterministic world generator (worlds/README.md).
add_library(oto_worldgen_lib
  worldgen/src/world_builder.cpp
  worldgen/src/world_prisms.cpp
  worldgen/src/route_ground.cpp
  worldgen/src/worldgen_layouts.cpp
  worldgen/src/worldgen_maze.cpp
  worldgen/src/worldgen_indoor.cpp
  worldgen/src/worldgen_garage.cpp
  worldgen/src/worldgen_mini.cpp
  worldgen/src/worldgen_rough.cpp
  worldgen/src/worldgen_rough_features.cpp
)
target_include_directories(oto_worldgen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/worldgen/include)
target_link_libraries(oto_worldgen_lib PUBLIC oto_sim_world PRIVATE oto_warnings)

# Off-screen rendering of runs (OSMesa software GL + libpng); only these
# files know OSMesa (render.hpp is the interface).
add_library(oto_render
  render/src/render_scene.cpp
  render/src/render_world.cpp
  render/src/render_camera.cpp
  render/src/render_overlay.cpp
  render/src/render_osmesa.cpp
  render/src/render_png.cpp
)
target_include_directories(oto_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render/include)
# OSMesa provides the GL entry points itself: do not link OpenGL::GL.
target_link_libraries(oto_render PUBLIC oto_sim_world PRIVATE PkgConfig::OSMESA PNG::PNG oto_warnings)

# The known-map oracle (oto_explore --method oracle): it reads the true mesh,
# so it is simulator code; it orders its viewpoints with the ATSP solver.
add_library(oto_oracle oracle/src/oracle.cpp)
target_include_directories(oto_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/oracle/include)
target_link_libraries(oto_oracle PUBLIC oto_sim oto_atsp PRIVATE oto_warnings)
