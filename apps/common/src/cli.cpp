#include "oto/apps/cli.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "oto/apps/app_common.hpp"
#include "oto/apps/build_info.hpp"

namespace oto::apps {

std::string version_line(const std::string& program) {
  const BuildInfo& b = build_info();
  std::string line = program + " " + b.version + " (commit " + b.commit;
  if (b.dirty) line += ", with uncommitted changes";
  return line + ")";
}

std::unique_ptr<CLI::App> make_command_line(const std::string& program, const std::string& description) {
  auto app = std::make_unique<CLI::App>(description, program);
  app->set_version_flag("--version", [program] { return version_line(program); }, "Print the version and commit, then exit");
  return app;
}

namespace {

std::optional<int> handle(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
  throw UsageError(e.what());
}

}  // namespace

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return handle(app, e);
  }
  return std::nullopt;
}

std::optional<int> parse_command_line(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return handle(app, e);
  }
  return std::nullopt;
}

std::string command_line_text(int argc, char** argv) {
  std::string text;
  for (int i = 0; i < argc; ++i) text += (i ? " " : "") + std::string(argv[i]);
  return text;
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(v > 0) || !std::isfinite(v))
          return "expected a positive number, got '" + text + "'";
        return {};
      },
      "POSITIVE");
}

CLI::Option* add_out_option(CLI::App& app, std::filesystem::path& out, const std::string& what) {
  return app.add_option("--out", out, what)->type_name("DIR");
}

CLI::Option* add_seed_option(CLI::App& app, uint64_t& seed, const std::string& what) {
  return app.add_option("--seed", seed, what)->type_name("N")->check(CLI::NonNegativeNumber)->capture_default_str();
}

CLI::Option* add_config_option(CLI::App& app, std::vector<std::filesystem::path>& files) {
  return app.add_option("--config", files, "A YAML file of settings; repeatable, later files override earlier ones")
      ->type_name("FILE.yaml")->allow_extra_args(false)->take_all();
}

CLI::Option* add_cache_dir_option(CLI::App& app, std::filesystem::path& dir) {
  return app.add_option("--cache-dir", dir, "Where computed ground truths are kept (default: $OTO_CACHE_DIR, "
                                            "else $XDG_CACHE_HOME/oto_explore, else ~/.cache/oto_explore)")
      ->type_name("DIR");
}

CLI::Option* add_quiet_option(CLI::App& app, bool& quiet) {
  return app.add_flag("--quiet", quiet, "No progress lines on stderr");
}

}  // namespace oto::apps
