// The programs' shared parts: command-line conventions and file hashes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "oto/apps/app_common.hpp"
#include "oto/apps/build_info.hpp"
#include "oto/apps/cli.hpp"
#include "oto/apps/provenance.hpp"

namespace oto::apps {
namespace {

std::optional<int> parse(CLI::App& app, std::vector<std::string> args) { return parse_command_line(app, args); }

TEST(CommandLine, HelpAndVersionStopWithExitCodeZero) {
  testing::internal::CaptureStdout();
  auto app = make_command_line("prog", "A test program.");
  EXPECT_EQ(parse(*app, {"--help"}), 0);
  auto app2 = make_command_line("prog", "A test program.");
  EXPECT_EQ(parse(*app2, {"--version"}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("Usage: prog"), std::string::npos);
  EXPECT_NE(out.find("prog " + build_info().version + " (commit " + build_info().commit), std::string::npos);
}

TEST(CommandLine, SharedOptionsParseAndBadValuesAreUsageErrors) {
  uint64_t seed = 1;
  std::vector<std::filesystem::path> configs;
  auto app = make_command_line("prog", "");
  add_seed_option(*app, seed);
  add_config_option(*app, configs);
  EXPECT_EQ(parse(*app, {"--seed", "18446744073709551615", "--config", "a.yaml", "--config", "b.yaml"}), std::nullopt);
  EXPECT_EQ(seed, 18446744073709551615ull);
  ASSERT_EQ(configs.size(), 2u);
  EXPECT_EQ(configs[1], "b.yaml");  // in the order given: later files override earlier ones
  for (const char* bad : {"-3", "x", "1.5"}) {
    auto again = make_command_line("prog", "");
    add_seed_option(*again, seed);
    EXPECT_THROW(parse(*again, {"--seed", bad}), UsageError) << bad;
  }
  auto unknown = make_command_line("prog", "");
  EXPECT_THROW(parse(*unknown, {"--speed", "3"}), UsageError);
}

TEST(CommandLine, PositiveNumberRejectsZeroNegativeAndText) {
  double v = 1.0;
  for (const char* bad : {"0", "-1", "abc", "inf", "nan", ""}) {
    auto app = make_command_line("prog", "");
    app->add_option("--factor", v)->check(positive_number());
    EXPECT_THROW(parse(*app, {"--factor", bad}), UsageError) << bad;
  }
  auto app = make_command_line("prog", "");
  app->add_option("--factor", v)->check(positive_number());
  EXPECT_EQ(parse(*app, {"--factor", "2.5"}), std::nullopt);
  EXPECT_EQ(v, 2.5);
}

TEST(Provenance, Sha256OfKnownInputs) {
  const auto dir = std::filesystem::temp_directory_path() / ("oto_sha_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "empty").close();
  std::ofstream(dir / "abc") << "abc";
  // FIPS 180-2 test vectors.
  EXPECT_EQ(file_sha256(dir / "empty"), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(file_sha256(dir / "abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_THROW(file_sha256(dir / "absent"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace oto::apps
