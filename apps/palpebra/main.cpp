// palpebra: eyelids that follow the eyes. Entry point of the command line.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "palpebra/io/load_limits.hpp"

namespace {

// The first word on the command line that is not an option (nor --limit's
// value): the subcommand the user asked for, or "" when there is none.
std::string requested_command(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--limit") {
      ++i;  // its value follows
      continue;
    }
    if (!arg.empty() && arg[0] == '-') continue;
    return std::string(arg);
  }
  return {};
}

// Contract (issue #16): an unknown subcommand is named, with the list of the
// commands, instead of CLI11's "A subcommand is required".
bool is_unknown_command(const CLI::App& app, const std::string& word) {
  if (word.empty()) return false;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->check_name(word)) return false;
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + sub->get_name();
  std::fprintf(stderr, "palpebra: error: unknown command '%s'; the commands are: %s (palpebra --help)\n",
               word.c_str(), names.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"palpebra: gaze in, living eyes out. Eyeballs and eyelids animated together."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "palpebra 0.1.0");
  // Loader limits (docs/limits.md): PALPEBRA_LIMITS, then --limit, which every
  // command accepts (fallthrough lets it follow the subcommand's name).
  std::vector<std::string> limit_settings;
  app.add_option("--limit", limit_settings,
                 "raise or lower a loader limit, NAME=VALUE (" + palpebra::io::load_limit_names() +
                     "; e.g. vertices=5e6, file_bytes=2Gi); also PALPEBRA_LIMITS=NAME=VALUE,...")
      ->type_name("NAME=VALUE");
  app.fallthrough();  // before the subcommands, which inherit it
  palpebra::cli::Runner run;
  palpebra::cli::add_info_command(app, run);
  palpebra::cli::add_pose_command(app, run);
  palpebra::cli::add_rig_command(app, run);
  palpebra::cli::add_calibrate_command(app, run);
  palpebra::cli::add_render_command(app, run);
  palpebra::cli::add_animate_command(app, run);
  palpebra::cli::add_demo_command(app, run);
  palpebra::cli::add_evaluate_command(app, run);
  palpebra::cli::add_bench_command(app, run);
  palpebra::cli::add_dataset_command(app, run);
  palpebra::cli::add_shapes_command(app, run);
  if (is_unknown_command(app, requested_command(argc, argv))) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  palpebra::io::LoadLimits limits = palpebra::io::default_load_limits();
  if (const char* env = std::getenv("PALPEBRA_LIMITS")) {
    if (auto ok = palpebra::io::apply_limit_settings(limits, env); !ok) {
      std::fprintf(stderr, "palpebra: error: PALPEBRA_LIMITS: %s\n", ok.error().message.c_str());
      return 2;
    }
  }
  for (const std::string& setting : limit_settings)
    if (auto ok = palpebra::io::apply_limit_settings(limits, setting); !ok) {
      std::fprintf(stderr, "palpebra: error: --limit: %s\n", ok.error().message.c_str());
      return 2;
    }
  palpebra::io::set_default_load_limits(limits);
  try {
    return run ? run() : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "palpebra: error: %s\n", e.what());
    return 1;
  }
}
