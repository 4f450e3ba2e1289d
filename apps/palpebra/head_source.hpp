// Where a command's head comes from: `--head default` (the shipped scanned head),
// `--head builtin` (the procedural head) or a file, with `--units` and `--rig` (the loading itself: palpebra/io/head_source.hpp,
// shared with the viewer).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/io/head_source.hpp"

namespace palpebra::cli {

// head ("default", "builtin" or a mesh file), units ("", "mm", "cm", "m"), rig (a rig file
// from `palpebra rig`; empty: rig on the fly). A type of its own, so that the
// calls below are not ambiguous with io::load_head.
struct HeadOptions : io::HeadSource {};

// Adds --head, --units and --rig to a subcommand.
void add_head_options(CLI::App& sub, HeadOptions& options);

// Loads (or generates) the head and rigs it.
Result<Head> load_head(const HeadOptions& options);

// Loads just the mesh (no rig needed), for commands such as `info`.
Result<Mesh> load_head_mesh(const HeadOptions& options);

}  // namespace palpebra::cli
