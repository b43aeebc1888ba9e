# Robot-side code. Links Eigen, OctoMap and PCL only: nothing here may know the
# simulator (no Embree, assimp, yaml-cpp, OSMesa, libpng).

# Message-like value types shared with the simulator (Eigen only).
add_library(oto_types INTERFACE)
target_include_directories(oto_types INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oto_types INTERFACE Eigen3::Eigen)

add_library(oto_planner
  src/occupancy_map.cpp
  src/atsp.cpp
  src/atsp_exact.cpp
  src/atsp_local_search.cpp
  src/tsplib.cpp
  src/frontier.cpp
  src/frontier_tracker.cpp
  src/frontier_inspection.cpp
  src/traversability.cpp
  src/graph_search.cpp
  src/blocked_sight_cache.cpp
  src/line_of_sight.cpp
  src/surface_coverage.cpp
  src/viewpoints.cpp
  src/viewpoint_graph.cpp
  src/viewpoint_selection.cpp
  src/viewpoint_commitment.cpp
  src/roadmap.cpp
  src/subspaces.cpp
  src/exploration_planner.cpp
  src/path_smoothing.cpp
  src/enclosed_region.cpp
  src/viewpoint_evaluation.cpp
  src/viewpoint_refinement.cpp
  src/volumetric_gain.cpp
  src/ground_sampler.cpp
  src/ground_edges.cpp
  src/ground_path.cpp
  src/nbvp.cpp
  src/ground_graph.cpp
  src/gbp.cpp
)
target_include_directories(oto_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(oto_planner SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(oto_planner PUBLIC oto_types Eigen3::Eigen octomap PRIVATE oto_warnings
  pcl_common pcl_kdtree pcl_search pcl_features pcl_sample_consensus pcl_segmentation pcl_filters)
include(${CMAKE_CURRENT_SOURCE_DIR}/tsp.cmake)
