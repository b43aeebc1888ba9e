// The JSON writer: exact bytes for the layouts our files use, and what it
// writes reads back (through nlohmann::json) as the values given.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "oto/json/writer.hpp"

namespace oto::json {
namespace {

TEST(JsonWriter, ObjectsOneKeyPerLineArraysOfScalarsOnOneLine) {
  Object inner;
  inner.add("median", 1.25, 3).add("p95", 2.0, 1);
  Object j;
  j.add("name", "a\"b").add("n", int64_t{-3}).add("ok", true ? uint64_t{7} : 0).add("t", inner);
  j.add("list", Array().push("x").push(int64_t{2}).push(0.5, 2));
  EXPECT_EQ(j.str(),
            "{\n"
            "  \"name\": \"a\\\"b\",\n"
            "  \"n\": -3,\n"
            "  \"ok\": 7,\n"
            "  \"t\": {\n"
            "    \"median\": 1.250,\n"
            "    \"p95\": 2.0\n"
            "  },\n"
            "  \"list\": [\"x\", 2, 0.50]\n"
            "}");
}

TEST(JsonWriter, ArraysOfObjectsOneCompactObjectPerLine) {
  Array trials;
  trials.push(Object().add("seed", uint64_t{1}).add_bool("done", true));
  trials.push(Object().add("seed", uint64_t{2}).add_bool("done", false));
  EXPECT_EQ(Object().add("trials", trials).str(),
            "{\n  \"trials\": [\n    {\"seed\": 1, \"done\": true},\n    {\"seed\": 2, \"done\": false}\n  ]\n}");
  EXPECT_EQ(Object().add("trials", Array()).str(), "{\n  \"trials\": []\n}");
}

TEST(JsonWriter, NonFiniteNumbersAreNullAndRoundTripIsExact) {
  const double third = 1.0 / 3.0;
  Object j;
  j.add("inf", std::numeric_limits<double>::infinity(), 3).add("nan", std::nan(""), 3).add_round_trip("third", third);
  const auto parsed = nlohmann::json::parse(j.str());
  EXPECT_TRUE(parsed["inf"].is_null());
  EXPECT_TRUE(parsed["nan"].is_null());
  EXPECT_EQ(parsed["third"].get<double>(), third);  // bit for bit
}

TEST(JsonWriter, ControlCharactersAreEscapedAndReadBack) {
  const std::string text = std::string("tab\there\nnew \x01 back\\slash");
  const auto parsed = nlohmann::json::parse(Object().add("s", text).str());
  EXPECT_EQ(parsed["s"].get<std::string>(), text);
}

}  // namespace
}  // namespace oto::json
