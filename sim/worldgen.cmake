# Deterministic world generator: geometry primitives, the four layouts and the
# oto_worldgen CLI that writes worlds/ (see worlds/README.md).

add_library(oto_worldgen_lib
  src/world_builder.cpp
  src/worldgen_layouts.cpp
  src/worldgen_maze.cpp
  src/worldgen_indoor.cpp
  src/worldgen_garage.cpp
  src/worldgen_mini.cpp
)
target_include_directories(oto_worldgen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oto_worldgen_lib PUBLIC oto_sim_mesh Eigen3::Eigen PRIVATE oto_warnings)
