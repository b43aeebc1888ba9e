#include "oto/atsp/tsplib.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace oto::atsp {
namespace {

// Dimension cap: the dense matrix of 5000 nodes is already 200 MB.
constexpr long kMaxDimension = 5000;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

class Parser {
 public:
  Parser(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

  TsplibInstance parse() {
    TsplibInstance inst;
    std::string line;
    while (std::getline(in_, line)) {
      ++line_no_;
      const std::string t = trim(line);
      if (t.empty()) continue;
      const auto colon = t.find(':');
      const std::string key = trim(t.substr(0, colon));
      const std::string value = colon == std::string::npos ? "" : trim(t.substr(colon + 1));
      if (key == "EDGE_WEIGHT_SECTION") {
        check_header();
        read_weights(inst.problem, value);
        return inst;
      }
      if (key == "EOF") break;
      if (colon == std::string::npos) fail("expected 'KEYWORD: value', got '" + t + "'");
      if (key == "NAME") inst.name = value;
      else if (key == "TYPE") inst.type = require(key, value, {"ATSP", "TSP"});
      else if (key == "DIMENSION") inst.problem.n = parse_dimension(value);
      else if (key == "EDGE_WEIGHT_TYPE") require(key, value, {"EXPLICIT"});
      else if (key == "EDGE_WEIGHT_FORMAT") require(key, value, {"FULL_MATRIX"});
      else if (key.find("_SECTION") != std::string::npos) fail("unsupported section " + key);
    }
    fail("no EDGE_WEIGHT_SECTION");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(source_ + ":" + std::to_string(line_no_) + ": " + what);
  }

  std::string require(const std::string& key, const std::string& value, std::initializer_list<const char*> ok) {
    for (const char* v : ok)
      if (value == v) {
        seen_.push_back(key);
        return value;
      }
    fail("unsupported " + key + " '" + value + "'");
  }

  int parse_dimension(const std::string& value) {
    long n = 0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || ptr != value.data() + value.size() || n < 1 || n > kMaxDimension)
      fail("DIMENSION '" + value + "' is not an integer in [1, " + std::to_string(kMaxDimension) + "]");
    seen_.push_back("DIMENSION");
    return static_cast<int>(n);
  }

  void check_header() const {
    // Defaults are not assumed: a file that omits these is probably not a full matrix.
    for (const char* key : {"TYPE", "DIMENSION", "EDGE_WEIGHT_TYPE", "EDGE_WEIGHT_FORMAT"})
      if (std::find(seen_.begin(), seen_.end(), key) == seen_.end())
        fail(std::string("EDGE_WEIGHT_SECTION before ") + key);
  }

  // Reads n*n numbers from the rest of the section line and the lines after it.
  void read_weights(AtspProblem& p, const std::string& rest_of_line) {
    const size_t want = static_cast<size_t>(p.n) * p.n;
    p.cost.clear();
    p.cost.reserve(want);
    std::string line = rest_of_line;
    bool first = true;
    while (first || std::getline(in_, line)) {
      if (!first) ++line_no_;
      first = false;
      std::istringstream tokens(line);
      std::string tok;
      while (tokens >> tok) {
        double w = 0;
        const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), w);
        const bool numeric = ec == std::errc() && ptr == tok.data() + tok.size();
        if (p.cost.size() == want) {
          if (numeric) fail("more than DIMENSION^2 = " + std::to_string(want) + " weights");
          return;  // EOF or a trailing section: ignored
        }
        if (!numeric) fail("bad weight '" + tok + "' (" + std::to_string(p.cost.size()) + " of " +
                           std::to_string(want) + " read)");
        p.cost.push_back(w);
      }
    }
    if (p.cost.size() != want)
      fail("expected " + std::to_string(want) + " weights, found " + std::to_string(p.cost.size()));
  }

  std::istream& in_;
  std::string source_;
  int line_no_ = 0;
  std::vector<std::string> seen_;
};

}  // namespace

TsplibInstance parse_tsplib(std::istream& in, const std::string& source) {
  TsplibInstance inst = Parser(in, source).parse();
  for (int i = 0; i < inst.problem.n; ++i)
    for (int j = 0; j < inst.problem.n; ++j)
      if (i != j && !std::isfinite(inst.problem.at(i, j)))
        throw std::runtime_error(source + ": weight " + std::to_string(i) + " -> " + std::to_string(j) +
                                 " is not finite");
  return inst;
}

TsplibInstance read_tsplib(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return parse_tsplib(in, path);
}

}  // namespace oto::atsp
