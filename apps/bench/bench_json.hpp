#pragma once
// Reading the JSON files oto_bench consumes (oto_explore's summary.json and
// run.json, the bench manifest, baselines) through nlohmann::json, with
// errors that name the file. Writing goes through oto/json/writer.hpp.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace oto::bench {

using Json = nlohmann::json;

// Reads and parses a file; throws InputError naming the file.
Json read_json_file(const std::filesystem::path& file);

// The member named key of an object; nullptr if absent (or j is not an object).
const Json* find(const Json& j, const std::string& key);
// find() through dots: "planner_ms.median".
const Json* find_path(const Json& j, const std::string& dotted);

// The number at key; throws InputError naming the file and the key.
double number(const Json& j, const char* key, const std::filesystem::path& file);

}  // namespace oto::bench
