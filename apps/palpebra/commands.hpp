// The palpebra command line: one executable, one file per subcommand.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>

namespace palpebra::cli {

// Each add_*_command registers a subcommand on `app`; when the subcommand is
// chosen, its run function is stored in `run` and main calls it. A run function
// returns the process exit code (0 on success), having printed any error.
using Runner = std::function<int()>;

void add_info_command(CLI::App& app, Runner& run);
void add_pose_command(CLI::App& app, Runner& run);
void add_rig_command(CLI::App& app, Runner& run);
void add_calibrate_command(CLI::App& app, Runner& run);
void add_render_command(CLI::App& app, Runner& run);
void add_animate_command(CLI::App& app, Runner& run);
void add_demo_command(CLI::App& app, Runner& run);
void add_evaluate_command(CLI::App& app, Runner& run);
void add_bench_command(CLI::App& app, Runner& run);
void add_dataset_command(CLI::App& app, Runner& run);
void add_shapes_command(CLI::App& app, Runner& run);

}  // namespace palpebra::cli
