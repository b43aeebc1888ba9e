# oto_bench: the benchmark harness (issue 5). It starts oto_explore as child
# processes and reads the folders they write, so it links neither the
# simulator nor the planner. The repository (worlds/, configs/, results/,
# scripts/plot_bench.py) is found through OTO_SOURCE_DIR (or --repo).
add_executable(oto_bench
  apps/oto_bench.cpp
  apps/bench_json.cpp
  apps/bench_layout.cpp
  apps/bench_cap.cpp
  apps/bench_spec.cpp
  apps/bench_process.cpp
  apps/bench_progress.cpp
  apps/bench_run.cpp
  apps/bench_merge.cpp
  apps/bench_report.cpp
  apps/bench_check.cpp
  apps/bench_runlog.cpp
)
target_compile_definitions(oto_bench PRIVATE OTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(oto_bench PRIVATE oto_warnings)
# Its default --oto-explore is the oto_explore beside it.
add_dependencies(oto_bench oto_explore)
