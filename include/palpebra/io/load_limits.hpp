// palpebra/io/load_limits.hpp: how much a loader accepts before it refuses a file.
//
// Files come from anywhere (scans, game assets, phone captures). Every loader in
// palpebra/io stops at these limits with an error naming the limit and how to
// raise it, instead of exhausting memory or the stack:
//   "big.obj:10000002: 10000001 vertices: over the limit vertices=10000000 (raise it with
//    --limit vertices=N, PALPEBRA_LIMITS=vertices=N or LoadLimits::max_vertices)"
// The table (names as --limit and PALPEBRA_LIMITS take them) is in docs/limits.md:
//   file_bytes    bytes of any one file read, external glTF buffers included   1 GiB
//   vertices      mesh vertices (OBJ 'v' lines; glTF POSITION, all primitives) 10,000,000
//   triangles     mesh triangles (after fan triangulation of OBJ polygons)     20,000,000
//   csv_rows      data rows of a CSV (gaze, Live Link Face, calibration)       10,000,000
//   nesting_depth nesting of arrays/objects/tables in a JSON or TOML file     64
//   gltf_nodes    node instances visited in a glTF scene graph                 100,000
//
// The loaders take a LoadLimits (MeshLoadOptions::limits, CsvLimits, the last
// argument of the JSON readers) whose default is default_load_limits(): the
// values above unless the program changed them with set_default_load_limits
// (the palpebra command line does, from PALPEBRA_LIMITS and --limit).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "palpebra/error.hpp"

namespace palpebra::io {

struct LoadLimits {
  size_t max_file_bytes = size_t(1) << 30;
  size_t max_vertices = 10'000'000;
  size_t max_triangles = 20'000'000;
  size_t max_csv_rows = 10'000'000;
  size_t max_nesting_depth = 64;
  size_t max_gltf_nodes = 100'000;
};

// The limits loaders use when not given others. Process-wide; change them
// before loading from several threads, not while.
LoadLimits default_load_limits();
void set_default_load_limits(const LoadLimits& limits);

// Applies "name=value[,name=value...]" to `limits` (names as in the table above;
// values are non-negative integers, written plainly, as 5e6, or with a suffix
// k, M, G (x1000) or Ki, Mi, Gi (x1024): "vertices=5e6,file_bytes=2Gi").
// On error `limits` is unchanged and the message lists the names.
Result<void> apply_limit_settings(LoadLimits& limits, std::string_view settings);

// "file_bytes, vertices, triangles, csv_rows, nesting_depth, gltf_nodes".
std::string load_limit_names();

// The message tail for a limit that was passed:
//   "<what>: over the limit <name>=<limit> (raise it with --limit <name>=N,
//    PALPEBRA_LIMITS=<name>=N or LoadLimits::<field>)"
// `name` is one of load_limit_names().
std::string over_limit(std::string_view what, std::string_view name, size_t limit);

}  // namespace palpebra::io
