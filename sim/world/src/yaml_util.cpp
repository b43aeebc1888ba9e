#include "oto/sim/yaml_util.hpp"

#include <algorithm>

namespace oto::sim::yaml {

YAML::Node load_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(file, "", "file does not exist");
  try {
    YAML::Node root = YAML::LoadFile(file);
    if (!root.IsMap()) throw InputError(file, "", "top level must be a map of keys");
    return root;
  } catch (const YAML::ParserException& e) {
    throw InputError(file, "", "YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                                   ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  } catch (const YAML::BadFile&) {
    throw InputError(file, "", "cannot read file");
  }
}

void Section::allow_only(std::initializer_list<const char*> keys) const {
  if (!node_.IsMap()) throw InputError(file_, path_, "expected a map");
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    const bool known = std::any_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; });
    if (!known) throw InputError(file_, key_path(key), "unknown key");
  }
}

void Section::allow_only(const std::vector<std::string>& keys) const {
  if (!node_.IsMap()) throw InputError(file_, path_, "expected a map");
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) throw InputError(file_, key_path(key), "unknown key");
  }
}

YAML::Node Section::required(const std::string& key) const {
  if (!has(key)) fail(key, "missing required key");
  return node_[key];
}

Section Section::section(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsMap()) fail(key, "expected a map");
  return Section(n, file_, key_path(key));
}

double Section::number(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, "expected a number");
  double v = 0.0;
  // +infinity (.inf) stands for "unbounded" where a key allows it (its
  // Config's validate() decides); NaN and -infinity are never a setting.
  const bool ok = YAML::convert<double>::decode(n, v) && (std::isfinite(v) || v > 0.0);
  if (!ok) fail(key, "expected a number (or .inf), got '" + n.Scalar() + "'");
  return v;
}

int Section::integer(const std::string& key) const {
  YAML::Node n = required(key);
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v)) fail(key, "expected an integer, got '" + (n.IsScalar() ? n.Scalar() : std::string("non-scalar")) + "'");
  if (v < -2147483647LL || v > 2147483647LL) fail(key, "integer out of range");
  return static_cast<int>(v);
}

bool Section::boolean(const std::string& key) const {
  YAML::Node n = required(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false");
  return v;
}

std::string Section::string(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

Eigen::Vector3d Section::vec3(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsSequence() || n.size() != 3) fail(key, "expected a list of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v[i]) || !std::isfinite(v[i]))
      fail(key, "expected a list of 3 finite numbers");
  }
  return v;
}

std::vector<Section> Section::list_of_maps(const std::string& key) const {
  YAML::Node n = required(key);
  if (!n.IsSequence()) fail(key, "expected a list");
  std::vector<Section> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string item = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) throw InputError(file_, item, "expected a map");
    out.emplace_back(n[i], file_, item);
  }
  return out;
}

}  // namespace oto::sim::yaml
