# The programs: the only place where the simulator, the robot side and I/O meet.

# Helpers every program shares: the command line (CLI11), usage errors, the
# cache folder, and the build's identity, regenerated at every build so that
# --version and run.json name the commit actually built.
set(OTO_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
set(OTO_LIBRARY_VERSIONS
  "Eigen=${Eigen3_VERSION}" "OctoMap=${octomap_VERSION}" "PCL=${PCL_VERSION}" "Embree=${embree_VERSION}"
  "assimp=${assimp_VERSION}" "yaml-cpp=${yaml-cpp_VERSION}" "OSMesa=${OSMESA_VERSION}" "libpng=${PNG_VERSION_STRING}"
  "CLI11=${CLI11_VERSION}" "nlohmann_json=${nlohmann_json_VERSION}" "OpenSSL=${OPENSSL_VERSION}")
list(JOIN OTO_LIBRARY_VERSIONS "|" OTO_LIBRARY_VERSIONS)  # one command-line word
add_custom_target(oto_build_info_gen
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_FILE=${OTO_BUILD_INFO_CPP}
          -DPROJECT_VERSION=${PROJECT_VERSION} "-DLIBRARIES=${OTO_LIBRARY_VERSIONS}"
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${OTO_BUILD_INFO_CPP}
  COMMENT "Build info (commit, libraries)" VERBATIM)
add_library(oto_app_common STATIC common/src/cli.cpp common/src/machine.cpp common/src/progress.cpp common/src/provenance.cpp common/src/world_arg.cpp ${OTO_BUILD_INFO_CPP})
add_dependencies(oto_app_common oto_build_info_gen)
target_include_directories(oto_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(oto_app_common PUBLIC CLI11::CLI11 oto_json PRIVATE OpenSSL::Crypto oto_warnings)

# The robot's software as the simulator runs it: a planner and navigation.
add_library(oto_robot_stack INTERFACE)
target_include_directories(oto_robot_stack INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/explore)
target_link_libraries(oto_robot_stack INTERFACE oto_sim oto_nav oto_planner_api)

# oto_explore: one run. The methods' registry and their parameters from the run's YAML files.
add_library(oto_app_config explore/planner_config.cpp explore/methods.cpp)
target_include_directories(oto_app_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/explore)
# The planner profiles (configs/tare_*.yaml) are found in the source tree
# unless OTO_CONFIG_DIR names another folder.
target_compile_definitions(oto_app_config PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(oto_app_config PUBLIC oto_sim oto_planners oto_robot_stack oto_app_common PRIVATE oto_oracle yaml-cpp oto_warnings)

add_executable(oto_explore explore/oto_explore.cpp)
target_compile_definitions(oto_explore PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(oto_explore PRIVATE oto_app_config oto_sim oto_render oto_oracle oto_planners oto_robot_stack oto_warnings)

# oto_bench: the benchmark harness. It starts oto_explore as child processes
# and reads the folders they write, so it links neither the simulator nor the
# planners. The repository (worlds/, configs/, results/, scripts/plot_bench.py)
# is found through OTO_SOURCE_DIR (or --repo).
add_executable(oto_bench
  bench/oto_bench.cpp
  bench/bench_json.cpp
  bench/bench_layout.cpp
  bench/bench_cap.cpp
  bench/bench_spec.cpp
  bench/bench_process.cpp
  bench/bench_progress.cpp
  bench/bench_run.cpp
  bench/bench_merge.cpp
  bench/bench_report.cpp
  bench/bench_check.cpp
  bench/bench_runlog.cpp
)
target_compile_definitions(oto_bench PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(oto_bench PRIVATE oto_app_common oto_json nlohmann_json::nlohmann_json oto_warnings)
# Its default --oto-explore is the oto_explore beside it.
add_dependencies(oto_bench oto_explore)

# Tools: a world's ground truth, the world generator, the ATSP solver.
add_executable(oto_groundtruth tools/oto_groundtruth.cpp)
target_compile_definitions(oto_groundtruth PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(oto_groundtruth PRIVATE oto_sim oto_app_common oto_warnings)
add_executable(oto_worldgen tools/oto_worldgen.cpp)
target_link_libraries(oto_worldgen PRIVATE oto_worldgen_lib oto_app_common oto_warnings)
add_executable(oto_tsp tools/oto_tsp.cpp)
target_link_libraries(oto_tsp PRIVATE oto_atsp oto_app_common oto_json oto_warnings)
