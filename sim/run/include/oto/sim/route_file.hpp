#pragma once
// A route file: waypoints from a CSV file with header x,y,z.

#include <filesystem>

#include "oto/core/pose.hpp"

namespace oto::sim {

// Reads x,y,z rows (header required). Throws InputError naming the file and row.
Path load_route_csv(const std::filesystem::path& csv);

}  // namespace oto::sim
