#pragma once
// Enclosed sub-region detection (OTO paper §III-B, Algorithm 1).
//
// Why: a greedy planner leaves small side rooms half explored and must come
// back for them later. When the robot stands in a region closed on at least
// three sides, the planner prefers the viewpoints inside it (cost c_r = 0).
//
// Pipeline, all in a robot-centred frame with the map's x/y axes:
//  1. Crop the box |dx|, |dy| <= box_size_xy_m / 2 around the robot, z from
//     base + ground_height_m (lower points are ground, removed) to base +
//     box_height_m. The paper centres its 20 x 20 x 5 m box on the robot; for a
//     ground robot everything below its base is ground anyway, so the box
//     starts at the base.
//  2. Sample uniformly: in each r-voxel keep the point nearest the voxel
//     centre (what pcl::UniformSampling does, but with ordered, reproducible
//     output).
//  3. Normal of each sample from its n nearest neighbours in the whole
//     preprocessed cloud, oriented towards the robot; NaN normals and normals
//     tilted more than alpha_max out of the XOY plane (floors, ceilings,
//     clutter tops) are dropped.
//  4. The paper assigns each normal by its DIRECTION (not the sample's
//     position) to one of four quadrants and calls a quadrant occupied when it
//     holds more than lambda normals (Algorithm 1; the prose says "at least").
//     Taken literally (quadrant = signs of n_x, n_y), a wall parallel to a map
//     axis - the usual case - has its normals on a quadrant border, noise splits
//     them over two quadrants, and a corridor or an L-corner would count as 4
//     quadrants. So the four 90-degree sectors are centred on the dominant wall
//     normal direction (4-fold circular mean of the normal headings): each
//     planar wall then falls well inside one sector, whatever its orientation.
//     For walls along the map axes the sectors are centred on +x, +y, -x, -y.
//  5. Enclosed when at least min_occupied_quadrants (paper: 3) are occupied.
//  6. Per occupied quadrant, RANSAC fits a vertical plane to the quadrant's
//     samples - as a line through their XY projections, which is the same
//     thing for a vertical plane and has no degenerate (stacked or collinear)
//     draws. The box is the union of the inliers' x/y extents (paper eq. 1).
//     A side without a wall (U-shaped room) is thereby bounded by the ends of
//     the two walls that meet it, known to about r/2, and never reaches beyond
//     the cropped cloud. z spans base .. base + box_height_m.
//
// Deterministic: no hashing order or clock enters; PCL's RANSAC is seeded with
// its fixed default seed on every call.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace oto::planners::oto {

struct EnclosedRegion {
  Eigen::AlignedBox3d box_W;
  Eigen::Vector3d centre_W;
  int occupied_quadrants = 0;
};

class EnclosedRegionDetector {
 public:
  struct Config {
    double box_size_xy_m = 20.0, box_height_m = 5.0;  // local cloud box around the robot (paper: 20 x 20 x 5)
    double ground_height_m = 0.3;       // points below robot base z + this are ground, removed
    double sample_radius_m = 1.0;       // uniform sampling interval r
    int normal_neighbours = 50;         // n: neighbours a normal is fitted to
    double max_normal_tilt_deg = 15.0;  // alpha_max: steeper normals (out of the XOY plane) are dropped
    int quadrant_threshold = 4;         // lambda: occupied when a quadrant holds more normals than this
    int min_occupied_quadrants = 3;     // enclosed if at least this many quadrants are occupied
    double ransac_distance_m = 0.2;     // RANSAC inlier distance to a wall plane
    // The keys a config file sets (see oto/sim/yaml_fields.hpp).
    static void fields(auto& v, auto& c) {
      v("box_size_xy_m", c.box_size_xy_m);
      v("box_height_m", c.box_height_m);
      v("ground_height_m", c.ground_height_m);
      v("sample_radius_m", c.sample_radius_m);
      v("normal_neighbours", c.normal_neighbours);
      v("max_normal_tilt_deg", c.max_normal_tilt_deg);
      v("quadrant_threshold", c.quadrant_threshold);
      v("min_occupied_quadrants", c.min_occupied_quadrants);
      v("ransac_distance_m", c.ransac_distance_m);
    }
    void validate() const;              // throws std::invalid_argument("field: reason")
  };

  // No `const Config& c = {}`: a nested struct's default member initialisers
  // are not usable in a default argument inside the enclosing class.
  EnclosedRegionDetector();
  explicit EnclosedRegionDetector(const Config& c);

  // points_W: the robot's local point cloud (e.g. the map's occupied surface
  // points; non-finite points are ignored); robot_W: robot base, must be finite.
  // nullopt when the region around the robot is not enclosed.
  std::optional<EnclosedRegion> detect(const std::vector<Eigen::Vector3d>& points_W,
                                       const Eigen::Vector3d& robot_W) const;

  const Config& config() const { return config_; }

 private:
  Config config_;
};

}  // namespace oto::planners::oto
