# Simulator side: the true world (meshes, ray casting, vehicle, ground truth),
# configuration and I/O. The programs in apps/ are where sim and planners meet.

# Meshes (assimp) - used by everything on the simulator side.
add_library(oto_sim_mesh src/mesh.cpp)
target_include_directories(oto_sim_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oto_sim_mesh PUBLIC oto_core Eigen3::Eigen PRIVATE assimp::assimp oto_warnings)

include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/worldgen.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/core.cmake)

# The reachable ground graph (shared by the ground truth and the oracle), and
# the known-map oracle (oto_explore --method oracle): it reads the true mesh,
# so it is simulator code; it uses the ATSP solver.
target_sources(oto_sim PRIVATE src/reachable_ground.cpp)
add_library(oto_oracle src/oracle.cpp)
target_link_libraries(oto_oracle PUBLIC oto_sim oto_atsp PRIVATE oto_warnings)
