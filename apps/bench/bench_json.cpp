#include "bench_json.hpp"

#include <cstdlib>
#include <stdexcept>

#include "bench_common.hpp"

namespace oto::bench {

// Recursive descent over the text; depth is bounded so a hostile file cannot
// overflow the stack.
class JsonParser {
 public:
  explicit JsonParser(const std::string& text) : text_(text) {}

  Json document() {
    Json value = parse_value(0);
    skip_space();
    if (pos_ != text_.size()) fail("trailing characters");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON error at offset " + std::to_string(pos_) + ": " + what);
  }

  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' ||
                                   text_[pos_] == '\r' || text_[pos_] == '\t'))
      ++pos_;
  }

  // Skips space, then consumes c if it is next.
  bool take(char c) {
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != c) return false;
    ++pos_;
    return true;
  }

  // After an item of an object or array: true on ',', false on `close`.
  bool more_items(char close) {
    if (take(',')) return true;
    if (take(close)) return false;
    fail(std::string("expected ',' or '") + close + "'");
  }

  bool consume(const char* word) {
    const std::string w(word);
    if (text_.compare(pos_, w.size(), w) != 0) return false;
    pos_ += w.size();
    return true;
  }

  Json parse_value(int depth) {
    if (depth > 64) fail("nested too deeply");
    skip_space();
    if (pos_ >= text_.size()) fail("unexpected end");
    Json v;
    const char c = text_[pos_];
    if (c == '{') {
      v.type_ = Json::Type::kObject;
      ++pos_;
      if (take('}')) return v;
      do {
        skip_space();
        if (pos_ >= text_.size() || text_[pos_] != '"') fail("expected a key");
        v.keys_.push_back(parse_string());
        if (!take(':')) fail("expected ':'");
        v.items_.push_back(parse_value(depth + 1));
      } while (more_items('}'));
      return v;
    }
    if (c == '[') {
      v.type_ = Json::Type::kArray;
      ++pos_;
      if (take(']')) return v;
      do {
        v.items_.push_back(parse_value(depth + 1));
      } while (more_items(']'));
      return v;
    }
    if (c == '"') {
      v.type_ = Json::Type::kString;
      v.string_ = parse_string();
      return v;
    }
    if (consume("true")) {
      v.type_ = Json::Type::kBool;
      v.boolean_ = true;
      return v;
    }
    if (consume("false")) {
      v.type_ = Json::Type::kBool;
      return v;
    }
    if (consume("null")) return v;
    if (c == '-' || (c >= '0' && c <= '9')) {
      const char* begin = text_.c_str() + pos_;
      char* end = nullptr;
      v.number_ = std::strtod(begin, &end);
      if (end == begin) fail("bad number");
      pos_ += static_cast<size_t>(end - begin);
      v.type_ = Json::Type::kNumber;
      return v;
    }
    fail(std::string("unexpected character '") + c + "'");
  }

  std::string parse_string() {
    ++pos_;  // opening quote
    std::string out;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) break;
      c = text_[pos_++];
      switch (c) {
        case 'n':
          out += '\n';
          break;
        case 't':
          out += '\t';
          break;
        case 'r':
          out += '\r';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'u': {
          if (pos_ + 4 > text_.size()) fail("bad \\u escape");
          const unsigned code =
              static_cast<unsigned>(std::stoul(text_.substr(pos_, 4), nullptr, 16));
          pos_ += 4;
          // Our files are ASCII; anything else is kept as UTF-8 (no surrogate pairs).
          if (code < 0x80) {
            out += static_cast<char>(code);
          } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
          } else {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
          }
          break;
        }
        default:
          out += c;  // \" \\ \/
      }
    }
    if (pos_ >= text_.size()) fail("unterminated string");
    ++pos_;  // closing quote
    return out;
  }

  const std::string& text_;
  size_t pos_ = 0;
};

Json Json::parse(const std::string& text) { return JsonParser(text).document(); }

const Json* Json::find(const std::string& key) const {
  if (type_ != Type::kObject) return nullptr;
  for (size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] == key) return &items_[i];
  return nullptr;
}

const Json* Json::find_path(const std::string& dotted) const {
  const Json* node = this;
  size_t start = 0;
  while (node) {
    const size_t dot = dotted.find('.', start);
    node = node->find(
        dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

Json read_json_file(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  try {
    return Json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

std::string json_quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace oto::bench
