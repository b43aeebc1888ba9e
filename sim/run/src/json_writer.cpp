#include "oto/sim/json_writer.hpp"

#include <cmath>
#include <cstdio>

namespace oto::sim {

std::string JsonObject::quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

JsonObject& JsonObject::add(const std::string& key, const std::string& value) {
  items_.emplace_back(key, quote(value));
  nested_.push_back(false);
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, double value, int decimals) {
  char buf[64];
  if (std::isfinite(value)) std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  else std::snprintf(buf, sizeof(buf), "null");
  items_.emplace_back(key, buf);
  nested_.push_back(false);
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, int64_t value) {
  items_.emplace_back(key, std::to_string(value));
  nested_.push_back(false);
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, uint64_t value) {
  items_.emplace_back(key, std::to_string(value));
  nested_.push_back(false);
  return *this;
}

JsonObject& JsonObject::add_bool(const std::string& key, bool value) {
  items_.emplace_back(key, value ? "true" : "false");
  nested_.push_back(false);
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, const JsonObject& object) {
  items_.emplace_back(key, std::to_string(children_.size()));
  nested_.push_back(true);
  children_.push_back(object);
  return *this;
}

std::string JsonObject::str(int indent) const {
  const std::string pad(indent + 2, ' ');
  std::string out = "{\n";
  for (size_t i = 0; i < items_.size(); ++i) {
    out += pad + quote(items_[i].first) + ": ";
    out += nested_[i] ? children_[std::stoul(items_[i].second)].str(indent + 2) : items_[i].second;
    out += i + 1 < items_.size() ? ",\n" : "\n";
  }
  return out + std::string(indent, ' ') + "}";
}

}  // namespace oto::sim
