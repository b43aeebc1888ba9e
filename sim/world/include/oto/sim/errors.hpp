#pragma once
// Errors for bad user input (files, config keys, start poses). Apps turn them
// into one line on stderr and exit code 2.

#include <stdexcept>
#include <string>

namespace oto::sim {

class InputError : public std::runtime_error {
 public:
  // file: the offending file; key: dotted key path inside it (may be empty).
  InputError(const std::string& file, const std::string& key, const std::string& what)
      : std::runtime_error(format(file, key, what)), file_(file), key_(key) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  static std::string format(const std::string& file, const std::string& key,
                            const std::string& what) {
    std::string out = file;
    if (!key.empty()) out += ": key '" + key + "'";
    return out + ": " + what;
  }
  std::string file_;
  std::string key_;
};

}  // namespace oto::sim

namespace oto::sim {

// Thrown by Config::validate(): names the offending key relative to the config
// section. The loader prefixes the section and the file.
class ConfigValueError : public std::invalid_argument {
 public:
  ConfigValueError(const std::string& key, const std::string& what)
      : std::invalid_argument(key + ": " + what), key_(key), reason_(what) {}
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string key_;
  std::string reason_;
};

}  // namespace oto::sim
