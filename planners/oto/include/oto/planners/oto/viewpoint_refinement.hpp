#pragma once
// OTO's viewpoint refinement (paper §III-C, Algorithm 2): viewpoints within
// D_thr of each other that see each other (line of sight in the map, so no
// wall between them) are replaced by one viewpoint at their centroid, whose
// gain is the members' average. Fewer, more central stops give the ATSP a
// less tortuous tour.
//
// What the centroid stands for: it is placed on the reachable lattice node
// nearest the centroid on the members' level, and it can only deliver what
// the sensor sees from there. So it takes over a member only if it sees at
// least min_seen_fraction of that member's gain, keeps the union of the
// taken members' targets it sees, and ranks with the members' average gain
// (Viewpoint::rank_scale = mean member gain / its own gain, at most 1).
// Members it does not take stay candidates; a cluster left with one member
// is not merged. (A centroid that keeps targets it cannot see is revisited
// for ever: the robot stands on it and nothing changes.)

#include "oto/perception/graph_search.hpp"
#include "oto/perception/occupancy_map.hpp"
#include "oto/planners/tare/viewpoints.hpp"

namespace oto::planners::oto {

struct RefinementConfig {
  double radius_m = 7.0;           // D_thr (paper Table I)
  double max_level_diff_m = 1.0;   // members on one deck only
  double min_seen_fraction = 0.5;  // of a member's gain the centroid must see to take it over
  void validate() const;           // throws std::invalid_argument("field: reason")
};

struct RefinementStats {
  size_t clusters = 0;        // merged groups
  size_t merged_members = 0;  // viewpoints folded into them
};

// Processes viewpoints by decreasing gain (index breaks ties), each not yet
// taken gathering the untaken ones within radius, nearest first, that have a
// line of sight to it and to the first seven members gathered (to every
// member would cost O(k^2) rays for the hundreds of viewpoints a 7 m disc
// holds at 0.6 m). Rewrites local.viewpoints; the lattice is unchanged.
// view: the sensor model of the viewpoints (height, FoV); range_m: the coverage range.
RefinementStats refine_viewpoints(tare::LocalViewpoints& local, const perception::OccupancyMap& map,
                                  const perception::DistanceField& robot_field,
                                  const RefinementConfig& config, const tare::ViewpointConfig& view,
                                  double range_m);

}  // namespace oto::planners::oto
