#pragma once
// The one JSON writer of our outputs (summary.json, run.json, bench.json,
// baselines): objects keep their keys in the order added and numbers are
// printed with a fixed number of decimals, so that files diff cleanly and the
// same run gives the same bytes. Non-finite numbers become null. Reading is
// nlohmann::json's job.
//
// Layout: objects one key per line; arrays of scalars on one line; arrays of
// objects one compact object per line.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace oto::json {

class Array;

class Object {
 public:
  Object& add(const std::string& key, const std::string& value);
  Object& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  Object& add(const std::string& key, double value, int decimals = 6);
  Object& add(const std::string& key, int64_t value);
  Object& add(const std::string& key, int value) { return add(key, static_cast<int64_t>(value)); }
  Object& add(const std::string& key, uint64_t value);
  Object& add_bool(const std::string& key, bool value);
  // The shortest text that reads back as the same double.
  Object& add_round_trip(const std::string& key, double value);
  Object& add(const std::string& key, const Object& object);
  Object& add(const std::string& key, const Array& array);

  bool empty() const { return items_.empty(); }
  std::string str(int indent = 0) const;  // multi-line
  std::string str_inline() const;         // one line

 private:
  struct Item;
  Object& scalar(const std::string& key, std::string text);
  std::vector<std::shared_ptr<const Item>> items_;  // shared: copies of an Object are cheap
};

class Array {
 public:
  Array& push(const std::string& value);
  Array& push(double value, int decimals);
  Array& push(int64_t value);
  Array& push(const Object& object);

  bool empty() const { return items_.empty(); }
  std::string str(int indent = 0) const;

 private:
  std::vector<std::string> scalars_;  // JSON text, when the array holds scalars
  std::vector<Object> objects_;       // when it holds objects
  std::vector<bool> is_object_;
  std::vector<size_t> items_;         // index into scalars_ or objects_
};

// A JSON string literal.
std::string quote(const std::string& s);
// A number with `decimals` decimals, or null when not finite.
std::string number(double value, int decimals);

}  // namespace oto::json
