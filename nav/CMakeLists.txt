# Robot-side navigation: from a planner's motion goal and the robot's own
# odometry to velocity commands (today: the path follower). Knows nothing of
# the simulator. Namespace: oto::nav.
add_library(oto_nav src/path_follower.cpp src/terrain_map.cpp src/path_library.cpp src/local_planner.cpp src/cmu_follower.cpp src/navigator.cpp src/motion_watch.cpp src/safety_check.cpp src/gap_approach.cpp)
target_include_directories(oto_nav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oto_nav PUBLIC oto_core PRIVATE oto_warnings)
