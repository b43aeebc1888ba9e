# Simulator side: the true world (meshes, ray casting, vehicle, ground truth),
# configuration and I/O. Apps in sim/apps are where sim and planner meet.

# Meshes (assimp) - used by everything on the simulator side.
add_library(oto_sim_mesh src/mesh.cpp)
target_include_directories(oto_sim_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oto_sim_mesh PUBLIC oto_types Eigen3::Eigen PRIVATE assimp::assimp oto_warnings)

include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/worldgen.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/bench.cmake)

# The reachable ground graph (shared by the ground truth and the oracle), and
# the known-map oracle (oto_explore --method oracle): it reads the true mesh,
# so it is simulator code; it uses the planner library for its ATSP solver only.
target_sources(oto_sim PRIVATE src/reachable_ground.cpp)
add_library(oto_oracle src/oracle.cpp)
target_link_libraries(oto_oracle PUBLIC oto_sim oto_planner PRIVATE oto_warnings)
target_link_libraries(oto_explore PRIVATE oto_oracle)
