# Reading and writing files shared by the simulator and the programs.

# Our JSON writer (fixed decimals, keys in order); reading goes through nlohmann::json.
add_library(oto_json json/src/writer.cpp)
target_include_directories(oto_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/json/include)
target_link_libraries(oto_json PRIVATE oto_warnings)
