#pragma once
// Minimal ordered JSON object builder for summaries (flat values and nested
// objects). Numbers are printed with fixed precision so files diff cleanly.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace oto::sim {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  JsonObject& add(const std::string& key, double value, int decimals = 6);
  JsonObject& add(const std::string& key, int64_t value);
  JsonObject& add(const std::string& key, int value) { return add(key, static_cast<int64_t>(value)); }
  JsonObject& add(const std::string& key, uint64_t value);
  JsonObject& add_bool(const std::string& key, bool value);
  JsonObject& add(const std::string& key, const JsonObject& object);
  std::string str(int indent = 0) const;

 private:
  static std::string quote(const std::string& s);
  std::vector<std::pair<std::string, std::string>> items_;  // key, JSON text
  std::vector<bool> nested_;
  std::vector<JsonObject> children_;
};

}  // namespace oto::sim
