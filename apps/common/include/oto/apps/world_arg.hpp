#pragma once
// A world on the command line: a path to a world YAML, or the name of one of
// the repository's worlds (worlds/NAME.yaml). Text with a '/' or ending in
// .yaml is a path; anything else is a name.

#include <filesystem>
#include <string>

namespace oto::apps {

bool is_world_path(const std::string& given);

// The world YAML that `given` names, checked to exist; throws UsageError
// naming `flag` otherwise. Names resolve in worlds_dir.
std::filesystem::path world_file(const std::string& given, const std::filesystem::path& worlds_dir,
                                 const std::string& flag);

// The repository's worlds folder: $OTO_WORLDS_DIR, else source_dir/worlds.
std::filesystem::path default_worlds_dir(const std::filesystem::path& source_dir);

}  // namespace oto::apps
