# The asymmetric TSP solver (Held-Karp up to 12 nodes, iterated local search
# beyond) and TSPLIB reading. Namespace: oto::atsp.
add_library(oto_atsp
  src/atsp.cpp
  src/atsp_exact.cpp
  src/atsp_local_search.cpp
  src/tsplib.cpp
)
target_include_directories(oto_atsp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oto_atsp PUBLIC oto_core PRIVATE oto_warnings)
