# ATSP command-line solver (TSPLIB full-matrix files -> one JSON line).
add_executable(oto_tsp ${CMAKE_CURRENT_SOURCE_DIR}/apps/oto_tsp.cpp)
target_link_libraries(oto_tsp PRIVATE oto_planner oto_warnings)
