# The robot's picture of the world from its scans: occupancy map (OctoMap),
# frontiers, traversability, line of sight, grid search, the roadmap of
# visited poses and path smoothing. Namespace: oto::perception.
add_library(oto_perception
  src/occupancy_map.cpp
  src/frontier.cpp
  src/traversability.cpp
  src/graph_search.cpp
  src/blocked_sight_cache.cpp
  src/line_of_sight.cpp
  src/roadmap.cpp
  src/path_geometry.cpp
  src/path_smoothing.cpp
  src/refusal_memory.cpp
)
target_include_directories(oto_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(oto_perception SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(oto_perception PUBLIC oto_core octomap PRIVATE oto_warnings)
