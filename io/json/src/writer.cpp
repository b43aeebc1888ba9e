#include "oto/json/writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace oto::json {

struct Object::Item {
  std::string key;
  std::string text;  // a scalar's JSON text
  std::shared_ptr<const Object> object;
  std::shared_ptr<const Array> array;
};

std::string quote(const std::string& s) {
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

std::string number(double value, int decimals) {
  if (!std::isfinite(value)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  return buf;
}

Object& Object::scalar(const std::string& key, std::string text) {
  items_.push_back(std::make_shared<const Item>(Item{key, std::move(text), nullptr, nullptr}));
  return *this;
}

Object& Object::add(const std::string& key, const std::string& value) {
  return scalar(key, quote(value));
}

Object& Object::add(const std::string& key, double value, int decimals) {
  return scalar(key, number(value, decimals));
}

Object& Object::add(const std::string& key, int64_t value) {
  return scalar(key, std::to_string(value));
}

Object& Object::add(const std::string& key, uint64_t value) {
  return scalar(key, std::to_string(value));
}

Object& Object::add_bool(const std::string& key, bool value) {
  return scalar(key, value ? "true" : "false");
}

Object& Object::add_round_trip(const std::string& key, double value) {
  std::string text = "null";
  if (std::isfinite(value)) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, value);
    text.assign(buf, res.ptr);
  }
  return scalar(key, text);
}

Object& Object::add(const std::string& key, const Object& object) {
  items_.push_back(std::make_shared<const Item>(Item{key, {}, std::make_shared<const Object>(object), nullptr}));
  return *this;
}

Object& Object::add(const std::string& key, const Array& array) {
  items_.push_back(std::make_shared<const Item>(Item{key, {}, nullptr, std::make_shared<const Array>(array)}));
  return *this;
}

std::string Object::str(int indent) const {
  const std::string pad(indent + 2, ' ');
  std::string out = "{\n";
  for (size_t i = 0; i < items_.size(); ++i) {
    const Item& item = *items_[i];
    out += pad + quote(item.key) + ": ";
    out += item.object ? item.object->str(indent + 2) : item.array ? item.array->str(indent + 2) : item.text;
    out += i + 1 < items_.size() ? ",\n" : "\n";
  }
  return out + std::string(indent, ' ') + "}";
}

std::string Object::str_inline() const {
  std::string out = "{";
  for (size_t i = 0; i < items_.size(); ++i) {
    const Item& item = *items_[i];
    out += (i ? ", " : "") + quote(item.key) + ": ";
    out += item.object ? item.object->str_inline() : item.array ? item.array->str() : item.text;
  }
  return out + "}";
}

Array& Array::push(const std::string& value) {
  items_.push_back(scalars_.size());
  is_object_.push_back(false);
  scalars_.push_back(quote(value));
  return *this;
}

Array& Array::push(double value, int decimals) {
  items_.push_back(scalars_.size());
  is_object_.push_back(false);
  scalars_.push_back(number(value, decimals));
  return *this;
}

Array& Array::push(int64_t value) {
  items_.push_back(scalars_.size());
  is_object_.push_back(false);
  scalars_.push_back(std::to_string(value));
  return *this;
}

Array& Array::push(const Object& object) {
  items_.push_back(objects_.size());
  is_object_.push_back(true);
  objects_.push_back(object);
  return *this;
}

std::string Array::str(int indent) const {
  if (objects_.empty()) {  // scalars: one line
    std::string out = "[";
    for (size_t i = 0; i < items_.size(); ++i) out += (i ? ", " : "") + scalars_[items_[i]];
    return out + "]";
  }
  const std::string pad(indent + 2, ' ');
  std::string out = "[";
  for (size_t i = 0; i < items_.size(); ++i) {
    out += (i ? ",\n" : "\n") + pad;
    out += is_object_[i] ? objects_[items_[i]].str_inline() : scalars_[items_[i]];
  }
  return out + "\n" + std::string(indent, ' ') + "]";
}

}  // namespace oto::json
