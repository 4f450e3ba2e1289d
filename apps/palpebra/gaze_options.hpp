// Gaze and blink options shared by pose, render and the other posing commands.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

namespace palpebra::cli {

struct GazeOptions {
  double yaw_deg = 0;
  double pitch_deg = 0;
  std::string look_at;  // "X,Y,Z" in mm, head frame
  double blink = 0;
  std::string au;       // "--au 1:0.5,5L:1" (docs/expressions.md)
  std::string emotion;  // "--emotion surprise:0.8"
};

void add_gaze_options(CLI::App& sub, GazeOptions& options);
// Just --au and --emotion (animate, whose gaze comes from its source).
void add_expression_options(CLI::App& sub, GazeOptions& options);
// The expression --au / --emotion ask for (zero when neither is given); errors
// name the option.
Result<Expression> expression_from(const GazeOptions& options);

// Validates the options (finite angles, blink in [0, 1], a well-formed look-at
// point, --au and --emotion as in docs/expressions.md: both given, their
// intensities add, each clamped to 1) and turns them into the engine's state for `head`. Angles beyond the
// eye's range are clamped; each clamp adds a warning.
Result<LidState> lid_state_from(const GazeOptions& options, const Head& head, std::vector<std::string>& warnings);

}  // namespace palpebra::cli
