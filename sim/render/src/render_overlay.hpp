#pragma once
// Internal to the renderer: what is drawn over the world: the trajectory
// (time-coloured, outlined, with start and end markers) and the legend.

#include <vector>

#include "oto/sim/render.hpp"
#include "render_camera.hpp"

namespace oto::sim::render_detail {

// Outline + coloured line for the path into frame, its start and end markers
// into markers_out (drawn last by the caller). `depth`: depth-test the
// visible pass against the opaque world (oblique); a faded ghost is drawn first.
void add_trajectory(Frame& frame, const Camera& cam, const RenderScene& scene, bool depth,
                    std::vector<Batch>& markers_out);
// Legend panel in the bottom-right corner (time colour bar, duration, and
// with scale_bar a scale bar).
void add_legend(Frame& frame, const RenderScene& scene, const Camera& cam, bool scale_bar);

}  // namespace oto::sim::render_detail
