#pragma once
// Drives a fixed route (waypoints from a CSV file with header x,y,z).

#include <filesystem>

#include "oto/sim/driver.hpp"

namespace oto::sim {

// Reads x,y,z rows (header required). Throws InputError naming the file and row.
Path load_route_csv(const std::filesystem::path& csv);

class RouteDriver : public Driver {
 public:
  explicit RouteDriver(Path route) : route_(std::move(route)) {}
  void on_scan(const Scan&, const VehicleState&) override {}
  DriverCommand plan(const DriverInput& input) override;

 private:
  Path route_;
  bool sent_ = false;
};

}  // namespace oto::sim
