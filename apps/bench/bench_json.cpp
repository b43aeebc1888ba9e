#include "bench_json.hpp"

#include "bench_common.hpp"

namespace oto::bench {

Json read_json_file(const fs::path& file) {
  const std::string text = read_text(file);
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line 3, column 5: ...".
    std::string what = e.what();
    const size_t close = what.find("] ");
    if (close != std::string::npos) what = what.substr(close + 2);
    throw InputError(file.string() + ": not valid JSON: " + what);
  }
}

const Json* find(const Json& j, const std::string& key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

const Json* find_path(const Json& j, const std::string& dotted) {
  const Json* at = &j;
  size_t start = 0;
  for (;;) {
    const size_t dot = dotted.find('.', start);
    at = find(*at, dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (!at || dot == std::string::npos) return at;
    start = dot + 1;
  }
}

double number(const Json& j, const char* key, const fs::path& file) {
  const Json* v = find(j, key);
  if (!v || !v->is_number()) throw InputError(file.string() + ": key '" + key + "' missing or not a number");
  return v->get<double>();
}

}  // namespace oto::bench
