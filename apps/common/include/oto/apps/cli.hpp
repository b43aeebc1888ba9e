#pragma once
// Command lines on CLI11 with the conventions every program shares:
// --help and --version print to stdout and exit 0, a bad argument is one line
// on stderr and exit code 2 (through guarded_main), and the options several
// programs have are declared here once, so they mean the same everywhere.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace oto::apps {

// A program's command line with --help and --version.
std::unique_ptr<CLI::App> make_command_line(const std::string& program, const std::string& description);

// Parses; returns the exit code when the program should stop at once (0 after
// --help or --version), nothing when it should go on. A bad argument throws
// UsageError with CLI11's one-line message.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv);
std::optional<int> parse_command_line(CLI::App& app, std::vector<std::string> args);

// The words of argv joined by spaces (for the run's records).
std::string command_line_text(int argc, char** argv);

// A check for options that take a positive, finite number.
CLI::Validator positive_number();

// --out DIR
CLI::Option* add_out_option(CLI::App& app, std::filesystem::path& out, const std::string& what);
// --seed N: the seed of the run's random numbers (a non-negative integer).
CLI::Option* add_seed_option(CLI::App& app, uint64_t& seed, const std::string& what = "the random seed");
// --config FILE.yaml, repeatable: later files override earlier ones.
CLI::Option* add_config_option(CLI::App& app, std::vector<std::filesystem::path>& files);
// --cache-dir DIR: where ground truths are cached.
CLI::Option* add_cache_dir_option(CLI::App& app, std::filesystem::path& dir);
// --quiet: no progress lines on stderr.
CLI::Option* add_quiet_option(CLI::App& app, bool& quiet);

}  // namespace oto::apps
