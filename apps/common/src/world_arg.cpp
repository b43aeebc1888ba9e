#include "oto/apps/world_arg.hpp"

#include <cstdlib>

#include "oto/apps/app_common.hpp"

namespace oto::apps {

bool is_world_path(const std::string& given) {
  const std::string suffix = ".yaml";
  return given.find('/') != std::string::npos ||
         (given.size() >= suffix.size() && given.compare(given.size() - suffix.size(), suffix.size(), suffix) == 0);
}

std::filesystem::path world_file(const std::string& given, const std::filesystem::path& worlds_dir,
                                 const std::string& flag) {
  const std::filesystem::path file = is_world_path(given) ? std::filesystem::absolute(given)
                                                          : worlds_dir / (given + ".yaml");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    if (is_world_path(given)) throw UsageError(flag + ": no such world file '" + given + "'");
    throw UsageError(flag + ": unknown world '" + given + "' (no " + file.string() + ")");
  }
  return file;
}

std::filesystem::path default_worlds_dir(const std::filesystem::path& source_dir) {
  if (const char* dir = std::getenv("OTO_WORLDS_DIR")) return dir;
  return source_dir / "worlds";
}

}  // namespace oto::apps
