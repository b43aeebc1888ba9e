#pragma once
// A small JSON reader for the files oto_bench consumes (oto_explore's
// summary.json, the bench manifest, baselines) and string quoting for the ones
// it writes. Objects keep their keys in file order.

#include <filesystem>
#include <string>
#include <vector>

namespace oto::bench {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  // Throws std::runtime_error naming the offset of the first error.
  static Json parse(const std::string& text);

  Type type() const { return type_; }
  bool is_number() const { return type_ == Type::kNumber; }
  bool is_string() const { return type_ == Type::kString; }
  bool is_array() const { return type_ == Type::kArray; }
  bool is_object() const { return type_ == Type::kObject; }
  double number() const { return number_; }
  bool boolean() const { return boolean_; }
  const std::string& string() const { return string_; }
  // Elements of an array or values of an object.
  const std::vector<Json>& items() const { return items_; }
  // The member named key of an object; nullptr if absent (or not an object).
  const Json* find(const std::string& key) const;
  // find() through dots: "planner_ms.median".
  const Json* find_path(const std::string& dotted) const;

 private:
  friend class JsonParser;
  Type type_ = Type::kNull;
  double number_ = 0.0;
  bool boolean_ = false;
  std::string string_;
  std::vector<std::string> keys_;
  std::vector<Json> items_;
};

// Reads and parses a file; throws InputError naming the file.
Json read_json_file(const std::filesystem::path& file);

// A JSON string literal for s.
std::string json_quote(const std::string& s);

}  // namespace oto::bench
