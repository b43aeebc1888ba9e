# Exploration planners. Robot side: Eigen, OctoMap and (OTO only) PCL; no
# simulator library (Embree, assimp, yaml-cpp, OSMesa, libpng) may appear
# here. Each folder is one module and its namespace (oto::planners::NAME).

# The API every planner implements. Namespace: oto::planners.
add_library(oto_planner_api INTERFACE)
target_include_directories(oto_planner_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/api/include)
target_link_libraries(oto_planner_api INTERFACE oto_core oto_perception)

# TARE's hierarchical planner: viewpoints, set cover, subspaces, the pipeline.
add_library(oto_tare
  tare/src/cycle_report.cpp
  tare/src/exploration_planner.cpp
  tare/src/exploration_lookahead.cpp
  tare/src/exploration_commitment.cpp
  tare/src/strategies.cpp
  tare/src/frontier_inspection.cpp
  tare/src/horizon_roll.cpp
  tare/src/lookahead.cpp
  tare/src/way_back.cpp
  tare/src/momentum.cpp
  tare/src/subspaces.cpp
  tare/src/surface_coverage.cpp
  tare/src/viewpoint_commitment.cpp
  tare/src/viewpoint_graph.cpp
  tare/src/viewpoint_selection.cpp
  tare/src/viewpoints.cpp
)
target_include_directories(oto_tare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tare/include)
# The config carries OTO's switches (oto_config.hpp, plain data) for the
# oto module's factory; TARE's code calls none of OTO's.
target_include_directories(oto_tare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/oto/include)
target_link_libraries(oto_tare PUBLIC oto_planner_api oto_perception oto_atsp PRIVATE oto_warnings)

# OTO's contributions (paper §III) as strategies of TARE's pipeline:
# selective frontiers, enclosed sub-regions and viewpoint costs, refinement.
# The only module that links PCL.
add_library(oto_oto
  oto/src/oto_planner.cpp
  oto/src/frontier_tracker.cpp
  oto/src/enclosed_region.cpp
  oto/src/viewpoint_evaluation.cpp
  oto/src/viewpoint_refinement.cpp
)
target_include_directories(oto_oto PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/oto/include)
target_link_libraries(oto_oto PUBLIC oto_perception oto_atsp oto_tare PRIVATE oto_warnings
  pcl_common pcl_kdtree pcl_search pcl_features pcl_sample_consensus pcl_segmentation pcl_filters)

# What the sampling baselines share: volumetric gain, ground sampling and edges.
add_library(oto_sampling
  sampling/src/volumetric_gain.cpp
  sampling/src/ground_sampler.cpp
  sampling/src/ground_edges.cpp
  sampling/src/ground_path.cpp
)
target_include_directories(oto_sampling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sampling/include)
target_link_libraries(oto_sampling PUBLIC oto_planner_api oto_perception PRIVATE oto_warnings)

add_library(oto_nbvp nbvp/src/nbvp.cpp)
target_include_directories(oto_nbvp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/nbvp/include)
target_link_libraries(oto_nbvp PUBLIC oto_sampling PRIVATE oto_warnings)

add_library(oto_gbp gbp/src/gbp.cpp gbp/src/ground_graph.cpp)
target_include_directories(oto_gbp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gbp/include)
target_link_libraries(oto_gbp PUBLIC oto_sampling PRIVATE oto_warnings)

# Every planner (what apps and tests link).
add_library(oto_planners INTERFACE)
target_link_libraries(oto_planners INTERFACE oto_tare oto_oto oto_nbvp oto_gbp)

# A fixed route (a world's route file, or the oracle's route), driven once.
add_library(oto_route route/src/route_planner.cpp)
target_include_directories(oto_route PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/route/include)
target_link_libraries(oto_route PUBLIC oto_planner_api oto_perception PRIVATE oto_warnings)
target_link_libraries(oto_planners INTERFACE oto_route)

# The example planner (docs/adding-a-planner.md): the nearest reachable frontier.
add_library(oto_nearest_frontier nearest_frontier/src/nearest_frontier.cpp)
target_include_directories(oto_nearest_frontier PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/nearest_frontier/include)
target_link_libraries(oto_nearest_frontier PUBLIC oto_planner_api oto_perception PRIVATE oto_warnings)
target_link_libraries(oto_planners INTERFACE oto_nearest_frontier)
