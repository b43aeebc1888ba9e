#pragma once
// The one way a Config's validate() reports a bad value: std::invalid_argument
// reading "key: what is wanted", which the config readers turn into a line
// naming the file and the section.

#include <stdexcept>
#include <string>

namespace oto {

inline void require_config(bool ok, const char* key, const char* what) {
  if (!ok) throw std::invalid_argument(std::string(key) + ": " + what);
}

}  // namespace oto
