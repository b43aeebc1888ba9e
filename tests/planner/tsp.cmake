# ATSP solver tests and benchmark (planner library only).
add_executable(test_atsp ${CMAKE_CURRENT_SOURCE_DIR}/planner/test_atsp.cpp)
target_link_libraries(test_atsp PRIVATE oto_atsp GTest::gtest_main oto_warnings)
target_include_directories(test_atsp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/planner)
target_compile_definitions(test_atsp PRIVATE OTO_TSPLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/tsplib")
gtest_discover_tests(test_atsp DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

if(OTO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_atsp ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_atsp.cpp)
  target_link_libraries(bench_atsp PRIVATE oto_atsp benchmark::benchmark oto_warnings)
  target_include_directories(bench_atsp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/planner)
  target_compile_definitions(bench_atsp PRIVATE OTO_TSPLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/tsplib")
endif()
