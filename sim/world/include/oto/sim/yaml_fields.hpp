#pragma once
// Reading and writing a Config through its declaration of keys. A Config
// declares each user-settable key once, in its own module:
//
//   static void fields(auto& v, auto& c) {
//     v("resolution_m", c.resolution_m);   // name (unit in the name), field
//     v.section("enclosed", c.enclosed);   // a nested Config with its own fields()
//   }
//
// (its default is the field's initializer, its range is checked by the
// Config's validate()). The readers here reject keys a Config does not
// declare, name the file and key of every error, and the writer emits the
// effective values as YAML.

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "oto/sim/yaml_util.hpp"

namespace oto::sim::yaml {

// The names a Config declares (keys and section names).
struct KeyLister {
  std::vector<std::string> keys;
  template <class T>
  void operator()(const char* key, const T&) { keys.emplace_back(key); }
  template <class C>
  void section(const char* key, const C&) { keys.emplace_back(key); }
  template <class V3>
  void xy(const char* key, const V3&) { keys.emplace_back(key); }
};

template <class C>
std::vector<std::string> declared_keys(const C& c) {
  KeyLister lister;
  C::fields(lister, c);
  return lister.keys;
}

// Runs c.validate() and reports its error against s: validate() throws
// ConfigValueError (simulator) or std::invalid_argument("field: reason")
// (robot side).
template <class C>
void validate_in(const Section& s, const C& c) {
  try {
    c.validate();
  } catch (const ConfigValueError& e) {
    s.fail(e);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const auto colon = what.find(": ");
    if (colon == std::string::npos) s.fail("", what);
    s.fail(what.substr(0, colon), what.substr(colon + 2));
  }
}

// Sets the declared keys present in s (others keep their value); `extra`
// names keys of s that another reader takes.
template <class C>
void read_fields(const Section& s, C& c, const std::vector<std::string>& extra = {});

struct FieldReader {
  const Section& s;
  template <class T>
  void operator()(const char* key, T& field) { s.maybe(key, field); }
  template <class C>
  void section(const char* key, C& sub) {
    if (!s.has(key)) return;
    const Section inner = s.section(key);
    read_fields(inner, sub);
    validate_in(inner, sub);
  }
  template <class V3>
  void xy(const char* key, V3& v) {  // one value for x and y
    if (s.has(key)) v.x() = v.y() = s.number(key);
  }
};

template <class C>
void read_fields(const Section& s, C& c, const std::vector<std::string>& extra) {
  std::vector<std::string> keys = declared_keys(c);
  keys.insert(keys.end(), extra.begin(), extra.end());
  s.allow_only(keys);
  FieldReader reader{s};
  C::fields(reader, c);
}

// Shortest text that reads back as the same double.
inline std::string number_text(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  std::string text(buf, r.ptr);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // stays a float in YAML
  return text;
}

struct FieldWriter {
  YAML::Emitter& out;
  void operator()(const char* key, double v) { out << YAML::Key << key << YAML::Value << number_text(v); }
  void operator()(const char* key, int v) { out << YAML::Key << key << YAML::Value << v; }
  void operator()(const char* key, bool v) { out << YAML::Key << key << YAML::Value << v; }
  void operator()(const char* key, const std::string& v) { out << YAML::Key << key << YAML::Value << v; }
  template <class C>
  void section(const char* key, const C& sub) {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    C::fields(*this, sub);
    out << YAML::EndMap;
  }
  template <class V3>
  void xy(const char* key, const V3& v) { (*this)(key, static_cast<double>(v.x())); }
};

// Writes c's declared keys into the map being emitted.
template <class C>
void write_fields(YAML::Emitter& out, const C& c) {
  FieldWriter writer{out};
  C::fields(writer, c);
}

}  // namespace oto::sim::yaml
