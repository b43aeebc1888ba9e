#include "oto/perception/refusal_memory.hpp"

#include "oto/perception/path_geometry.hpp"

namespace oto::perception {

void RefusalMemory::update(const std::vector<Eigen::Vector3d>& refused_W, double t_s, TraversabilityMap& trav) {
  if (memory_s_ <= 0.0) return;
  for (const Eigen::Vector3d& p : refused_W) places_.emplace_back(t_s, p);
  while (!places_.empty() && t_s - places_.front().first >= memory_s_) places_.pop_front();
  std::vector<Eigen::Vector3d> places;
  places.reserve(places_.size());
  for (const auto& [t, p] : places_) places.push_back(p);
  trav.set_blocked(places, radius_m_);
}

std::vector<Eigen::Vector3d> refused_places(const std::vector<Eigen::Vector3d>& refused_W, bool gave_up,
                                            const Path& path, const Eigen::Vector3d& robot_W) {
  std::vector<Eigen::Vector3d> out = refused_W;
  if (gave_up && path.waypoints_W.size() >= 2) out.push_back(point_ahead(path, robot_W, kUnreachedAhead_m));
  return out;
}

}  // namespace oto::perception
