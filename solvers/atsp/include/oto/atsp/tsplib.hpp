#pragma once
// Reader for TSPLIB explicit full-matrix instances (TYPE: ATSP or TSP,
// EDGE_WEIGHT_TYPE: EXPLICIT, EDGE_WEIGHT_FORMAT: FULL_MATRIX). Weights may
// span any number of lines. Anything after the n*n weights (EOF,
// DISPLAY_DATA_SECTION, ...) is ignored; unknown specification keywords
// before the section are ignored too (TSPLIB defines several we do not need).

#include <istream>
#include <string>

#include "oto/atsp/atsp.hpp"

namespace oto::atsp {

struct TsplibInstance {
  std::string name;  // NAME, or empty
  std::string type;  // "ATSP" or "TSP"
  AtspProblem problem;
};

// Throws std::runtime_error "<source>:<line>: <what>" naming the offending
// keyword or value; `source` is only used in messages.
TsplibInstance parse_tsplib(std::istream& in, const std::string& source);
// Same, from a file; an unreadable file is a std::runtime_error naming it.
TsplibInstance read_tsplib(const std::string& path);

}  // namespace oto::atsp
