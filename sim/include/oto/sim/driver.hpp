#pragma once
// What decides where the vehicle goes: a scripted route now, exploration
// planners later. The simulation loop calls it; it never sees the mesh.

#include <optional>
#include <string>

#include "oto/core/pose.hpp"
#include "oto/core/scan.hpp"
#include "oto/sim/vehicle.hpp"

namespace oto::sim {

enum class DriverStatus { kRunning, kDone, kStuck };

struct DriverInput {
  double t_s = 0.0;
  VehicleState vehicle;
  bool vehicle_has_path = false;  // false once the last path was driven to its end
};

struct DriverCommand {
  DriverStatus status = DriverStatus::kRunning;
  std::optional<Path> path;  // set: replace the vehicle's path (empty path = stop)
};

class Driver {
 public:
  virtual ~Driver() = default;
  // Every scan, as soon as it is taken (mapping happens here).
  virtual void on_scan(const Scan& scan, const VehicleState& vehicle) = 0;
  // Every planning period.
  virtual DriverCommand plan(const DriverInput& input) = 0;
};

}  // namespace oto::sim
