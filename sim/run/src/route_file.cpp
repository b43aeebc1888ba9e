#include "oto/sim/route_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "oto/sim/errors.hpp"

namespace oto::sim {

Path load_route_csv(const std::filesystem::path& csv) {
  const std::string file = csv.string();
  std::ifstream in(csv);
  if (!in) throw InputError(file, "", "route file does not exist or cannot be read");
  std::string line;
  if (!std::getline(in, line) || line.rfind("x,y,z", 0) != 0)
    throw InputError(file, "", "first line must be the header x,y,z");
  Path path;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    Eigen::Vector3d p;
    char comma1 = 0, comma2 = 0;
    if (!(ss >> p.x() >> comma1 >> p.y() >> comma2 >> p.z()) || comma1 != ',' || comma2 != ',' ||
        !p.allFinite())
      throw InputError(file, "row " + std::to_string(row), "expected three numbers x,y,z");
    path.waypoints_W.push_back(p);
  }
  if (path.waypoints_W.empty()) throw InputError(file, "", "route has no waypoints");
  return path;
}

}  // namespace oto::sim
