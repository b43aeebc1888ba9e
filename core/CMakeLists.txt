# Core value types shared by every module (poses, paths, scans, grids):
# header-only, Eigen only. Namespace: oto.
add_library(oto_core INTERFACE)
target_include_directories(oto_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oto_core INTERFACE Eigen3::Eigen)
