# Off-screen rendering of runs (OSMesa software GL + libpng). Only the
# render_*.cpp files know OSMesa; see sim/include/oto/sim/render.hpp.
add_library(oto_render
  src/render_scene.cpp
  src/render_world.cpp
  src/render_camera.cpp
  src/render_overlay.cpp
  src/render_osmesa.cpp
  src/render_png.cpp
)
target_include_directories(oto_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OSMesa provides the GL entry points itself: do not link OpenGL::GL.
target_link_libraries(oto_render PUBLIC oto_sim_mesh PRIVATE PkgConfig::OSMESA PNG::PNG oto_warnings)
