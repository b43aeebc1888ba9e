#include "oto/planners/tare/way_back.hpp"

#include "oto/perception/path_geometry.hpp"

namespace oto::planners::tare {

bool every_way_leads_back(const std::vector<Path>& ways_W, const Eigen::Vector3d& robot_W,
                          const Eigen::Vector2d& motion_dir, double probe_m) {
  if (ways_W.empty()) return false;
  for (const Path& way : ways_W) {
    if (way.waypoints_W.size() < 2) return false;
    const Eigen::Vector3d ahead = perception::point_ahead(way, way.waypoints_W.front(), probe_m);
    if ((ahead - robot_W).head<2>().dot(motion_dir) >= 0.0) return false;
  }
  return true;
}

bool lookahead_on_way_back(const Path& along_W, const Path& back_W, const Eigen::Vector3d& lookahead_W) {
  return perception::project_on_path(back_W, lookahead_W).offset_m <
         perception::project_on_path(along_W, lookahead_W).offset_m;
}

}  // namespace oto::planners::tare
