#pragma once
// OTO's contributions on top of TARE (paper §III), each switchable for
// ablations; all off is TARE.

#include "oto/planners/oto/enclosed_region.hpp"
#include "oto/planners/oto/viewpoint_evaluation.hpp"
#include "oto/planners/oto/viewpoint_refinement.hpp"

namespace oto::planners::oto {

struct OtoConfig {
  bool selective_frontiers = false;  // §III-A: frontiers updated from the changed cells only
  EvaluationConfig evaluation;       // §III-B: c_r (enclosed sub-regions), c_l, c_d
  EnclosedRegionDetector::Config enclosed;  // Algorithm 1 (used when evaluation.enclosed_cost)
  // Algorithm 1 is re-run once the robot is this far from where it last ran
  // (or after enclosed_redetect_s): the walls around a robot standing still
  // do not change, and each run costs milliseconds.
  double enclosed_redetect_m = 1.0;
  double enclosed_redetect_s = 5.0;
  bool refinement = false;  // §III-C: Algorithm 2
  RefinementConfig refine;
  bool any() const { return selective_frontiers || evaluation.any() || refinement; }
  // The keys a config file sets (see oto/sim/yaml_fields.hpp).
  static void fields(auto& v, auto& c) {
    v("selective_frontiers", c.selective_frontiers);
    v("enclosed_cost", c.evaluation.enclosed_cost);
    v("path_cost", c.evaluation.path_cost);
    v("direction_cost", c.evaluation.direction_cost);
    v("refinement", c.refinement);
    v("w_r", c.evaluation.w_r);
    v("w_l", c.evaluation.w_l);
    v("w_d", c.evaluation.w_d);
    v("refinement_radius_m", c.refine.radius_m);
    v("enclosed_redetect_m", c.enclosed_redetect_m);
    v("enclosed_redetect_s", c.enclosed_redetect_s);
    v.section("enclosed", c.enclosed);
  }
  void validate() const;  // throws std::invalid_argument("field: reason")
};

}  // namespace oto::planners::oto
