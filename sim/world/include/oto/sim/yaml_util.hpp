#pragma once
// Checked access to YAML nodes: every error names the file and the dotted key
// path (yaml-cpp's own "bad conversion" names neither). Used by the sim
// loaders and by the apps for the planner section.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "oto/sim/errors.hpp"

namespace oto::sim::yaml {

// Loads a YAML file; syntax errors become InputError with line and column.
YAML::Node load_file(const std::filesystem::path& path);

class Section {
 public:
  Section(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  const std::string& file() const { return file_; }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const std::string& key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }

  // Rejects keys not listed (typos must not silently fall back to defaults).
  void allow_only(std::initializer_list<const char*> keys) const;
  void allow_only(const std::vector<std::string>& keys) const;

  Section section(const std::string& key) const;  // required map
  double number(const std::string& key) const;
  int integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;
  Eigen::Vector3d vec3(const std::string& key) const;
  std::vector<Section> list_of_maps(const std::string& key) const;

  // Optional variants: leave `value` untouched if the key is absent.
  void maybe(const std::string& key, double& value) const { if (has(key)) value = number(key); }
  void maybe(const std::string& key, int& value) const { if (has(key)) value = integer(key); }
  void maybe(const std::string& key, bool& value) const { if (has(key)) value = boolean(key); }
  void maybe(const std::string& key, std::string& value) const { if (has(key)) value = string(key); }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file_, key_path(key), what);
  }
  // Re-throws a Config::validate() error with this section's file and path.
  [[noreturn]] void fail(const ConfigValueError& e) const { fail(e.key(), e.reason()); }

 private:
  YAML::Node required(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace oto::sim::yaml
