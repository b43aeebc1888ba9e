include(GoogleTest)

# One executable per area keeps rebuilds small; all run under ctest.
# Labels: unit (planner and simulator gtest programs), scenario (closed loop
# on mini, gtest), cli (the real programs through tests/cli/*.sh). The target
# oto_gtest_programs builds every gtest program but not the apps the cli tests
# need (scripts/test.sh --sanitize --unit: ctest -L 'unit|scenario').
function(oto_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE oto_sim oto_robot_stack oto_route GTest::gtest_main oto_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sim)
  target_compile_definitions(${name} PRIVATE
    OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OTO_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

# Planner tests link the planner library only: no simulator code, no Embree.
function(oto_planner_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE oto_planners GTest::gtest_main oto_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/planner)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

oto_planner_test(test_map_frontier planner/test_map_frontier.cpp)
oto_planner_test(test_traversability planner/test_traversability.cpp)
oto_planner_test(test_visibility planner/test_visibility.cpp)
oto_planner_test(test_viewpoint_graph planner/test_viewpoint_graph.cpp)
oto_planner_test(test_path_smoothing planner/test_path_smoothing.cpp)
oto_planner_test(test_enclosed_region planner/test_enclosed_region.cpp)
oto_planner_test(test_viewpoint_evaluation planner/test_viewpoint_evaluation.cpp)
oto_planner_test(test_viewpoint_refinement planner/test_viewpoint_refinement.cpp)
oto_planner_test(test_frontier_inspection planner/test_frontier_inspection.cpp)
oto_planner_test(test_escape planner/test_escape.cpp)
oto_planner_test(test_completion planner/test_completion.cpp)
oto_planner_test(test_volumetric_gain planner/test_volumetric_gain.cpp)
oto_planner_test(test_nbvp planner/test_nbvp.cpp)
oto_planner_test(test_gbp planner/test_gbp.cpp)
oto_planner_test(test_ground_path planner/test_ground_path.cpp)
oto_planner_test(test_route_planner planner/test_route_planner.cpp)
oto_planner_test(test_cell_map planner/test_cell_map.cpp)
oto_planner_test(test_viewpoint_commitment planner/test_viewpoint_commitment.cpp)
oto_planner_test(test_lookahead planner/test_lookahead.cpp)
oto_planner_test(test_way_back planner/test_way_back.cpp)
oto_planner_test(test_viewpoint_selection planner/test_viewpoint_selection.cpp)

oto_test(test_raycaster sim/test_raycaster.cpp)
oto_test(test_lidar sim/test_lidar.cpp)
oto_test(test_vehicle sim/test_vehicle.cpp)
oto_test(test_input_errors sim/test_input_errors.cpp)

if(OTO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_sim bench/bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE oto_sim oto_robot_stack oto_planners benchmark::benchmark oto_warnings)
  target_compile_definitions(bench_sim PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Harness timing (not google-benchmark): one replay of a route, medians per cycle.
  add_executable(bench_frontier bench/bench_frontier.cpp)
  target_include_directories(bench_frontier PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/scenario)
  target_link_libraries(bench_frontier PRIVATE oto_app_config oto_sim oto_planners oto_warnings)
  target_compile_definitions(bench_frontier PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
oto_test(test_ground_truth sim/test_ground_truth.cpp)

# Command-line behaviour (exit codes, files) through the real program.
add_test(NAME cli_bad_input COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME cli_help COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/help.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME cli_provenance COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/provenance.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME cli_determinism COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
oto_test(test_mesh sim/test_mesh.cpp)
oto_test(test_terrain sim/test_terrain.cpp)

# File formats and the programs' shared parts.
add_executable(test_json_writer io/test_json_writer.cpp)
target_link_libraries(test_json_writer PRIVATE oto_json nlohmann_json::nlohmann_json GTest::gtest_main oto_warnings)
gtest_discover_tests(test_json_writer DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
add_executable(test_app_common apps/test_app_common.cpp)
target_link_libraries(test_app_common PRIVATE oto_app_common GTest::gtest_main oto_warnings)
gtest_discover_tests(test_app_common DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(test_render sim/test_render.cpp)
target_link_libraries(test_render PRIVATE oto_render PNG::PNG GTest::gtest_main oto_warnings)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
oto_test(test_worlds sim/test_worlds.cpp)
add_test(NAME cli_worldgen COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/worldgen.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
# The generators' geometry primitives and route checks.
oto_test(test_world_builder sim/test_world_builder.cpp)
target_link_libraries(test_world_builder PRIVATE oto_worldgen_lib)
# The rough world: features, doors, route and ground truth.
oto_test(test_rough_world sim/test_rough_world.cpp)
target_link_libraries(test_rough_world PRIVATE oto_worldgen_lib)
include(${CMAKE_CURRENT_SOURCE_DIR}/planner/tsp.cmake)

# Where simulator and planner meet (as in the apps): planner parameters from
# YAML, and closed-loop scenarios.
oto_test(test_planner_config sim/test_planner_config.cpp)
target_link_libraries(test_planner_config PRIVATE oto_app_config)

add_executable(test_explore_mini scenario/test_explore_mini.cpp)
target_link_libraries(test_explore_mini PRIVATE oto_app_config oto_sim oto_planners GTest::gtest_main oto_warnings)
target_compile_definitions(test_explore_mini PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_explore_mini DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS scenario)

# Selective frontier updating against the full detector.
oto_planner_test(test_frontier_tracker planner/test_frontier_tracker.cpp)
add_executable(test_frontier_replay scenario/test_frontier_replay.cpp)
target_link_libraries(test_frontier_replay PRIVATE oto_app_config oto_sim oto_planners GTest::gtest_main oto_warnings)
target_compile_definitions(test_frontier_replay PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_frontier_replay DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS scenario)

# The benchmark harness (oto_bench): bad arguments, baseline/check/report on
# a synthetic bench folder, and real mini-world benches (whole, sharded,
# interrupted and resumed, capped).
add_test(NAME cli_bench_args COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_args.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME cli_bench_check COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_check.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
add_test(NAME cli_bench COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench.sh ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_bench PROPERTIES TIMEOUT 1500)

# The known-map oracle (oto_explore --method oracle): set cover, ground graph
# and plan on the mini world; its route driven by the simulator on mini.
oto_test(test_oracle sim/test_oracle.cpp)
target_link_libraries(test_oracle PRIVATE oto_oracle)
add_executable(test_oracle_mini scenario/test_oracle_mini.cpp)
target_link_libraries(test_oracle_mini PRIVATE oto_oracle oto_robot_stack oto_sim oto_planners GTest::gtest_main oto_warnings)
target_compile_definitions(test_oracle_mini PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_oracle_mini DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS scenario)

# The baselines NBVP and GBP in closed loop on mini.
add_executable(test_baselines_mini scenario/test_baselines_mini.cpp)
target_link_libraries(test_baselines_mini PRIVATE oto_app_config oto_sim oto_planners GTest::gtest_main oto_warnings)
target_compile_definitions(test_baselines_mini PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_baselines_mini DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS scenario)

# The robot's software between planner and body (apps::RobotStack, nav).
add_executable(test_robot_stack nav/test_robot_stack.cpp)
target_link_libraries(test_robot_stack PRIVATE oto_robot_stack GTest::gtest_main oto_warnings)
gtest_discover_tests(test_robot_stack DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Navigation tests link the navigation library only.
function(oto_nav_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE oto_nav GTest::gtest_main oto_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()
oto_nav_test(test_terrain_map nav/test_terrain_map.cpp)
oto_nav_test(test_local_planner nav/test_local_planner.cpp)
oto_nav_test(test_motion_watch nav/test_motion_watch.cpp)
oto_nav_test(test_safety_check nav/test_safety_check.cpp)
oto_nav_test(test_gap_approach nav/test_gap_approach.cpp)

# CMU's navigation in the closed loop on mini.
add_executable(test_local_navigation_mini scenario/test_local_navigation_mini.cpp)
target_link_libraries(test_local_navigation_mini PRIVATE oto_robot_stack oto_route GTest::gtest_main oto_warnings)
target_include_directories(test_local_navigation_mini PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/scenario)
target_compile_definitions(test_local_navigation_mini PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_local_navigation_mini DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS scenario)

# Methods through the registry (the example planner on mini).
add_executable(test_methods_mini scenario/test_methods_mini.cpp)
target_link_libraries(test_methods_mini PRIVATE oto_app_config GTest::gtest_main oto_warnings)
target_compile_definitions(test_methods_mini PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_methods_mini DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS scenario)

set_tests_properties(cli_help cli_provenance cli_bad_input cli_determinism cli_worldgen cli_bench_args cli_bench_check cli_bench
  PROPERTIES LABELS cli)

# Every gtest program in this folder (test_*), without the apps or benchmarks.
get_directory_property(oto_dir_targets BUILDSYSTEM_TARGETS)
list(FILTER oto_dir_targets INCLUDE REGEX "^test_")
add_custom_target(oto_gtest_programs)
add_dependencies(oto_gtest_programs ${oto_dir_targets})
