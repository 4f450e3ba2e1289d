// Shared by the fuzz targets: the entry point, the limits they load under, and
// the contracts a loader's answer must meet (checked on every input; a broken
// one aborts, which libFuzzer reports as a crash and saves).
//
// PALPEBRA_FUZZ_TARGET(format) { ... return loaded; } defines
//   bool palpebra::fuzz::load_<format>(const uint8_t* data, size_t size)
// (true when the input loaded) and, unless PALPEBRA_FUZZ_NO_MAIN is defined,
// libFuzzer's LLVMFuzzerTestOneInput calling it. The regression test
// (tests/fuzz) compiles the same files with PALPEBRA_FUZZ_NO_MAIN, where a broken
// contract throws instead of aborting.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "palpebra/error.hpp"
#include "palpebra/geometry/mesh.hpp"
#include "palpebra/io/load_limits.hpp"

namespace palpebra::fuzz {

// One per target (fuzz/<format>.cpp).
bool load_obj(const uint8_t* data, size_t size);
bool load_gltf(const uint8_t* data, size_t size);
bool load_rig_json(const uint8_t* data, size_t size);
bool load_calibration_json(const uint8_t* data, size_t size);
bool load_calibration_csv(const uint8_t* data, size_t size);
bool load_behaviour_toml(const uint8_t* data, size_t size);
bool load_behaviour_json(const uint8_t* data, size_t size);
bool load_gaze_csv(const uint8_t* data, size_t size);
bool load_livelink_csv(const uint8_t* data, size_t size);

// The default limits, with smaller meshes so each input stays fast; the inputs
// are at most a few hundred KiB, so the byte limit never decides.
inline io::LoadLimits limits() {
  io::LoadLimits l;
  l.max_vertices = 200'000;
  l.max_triangles = 400'000;
  l.max_gltf_nodes = 10'000;
  return l;
}

[[noreturn]] inline void broken(const std::string& what) {
#ifdef PALPEBRA_FUZZ_NO_MAIN
  throw std::logic_error("fuzz contract broken: " + what);
#else
  std::fprintf(stderr, "fuzz contract broken: %s\n", what.c_str());
  std::abort();
#endif
}

// A failure must be an error message that names the input (every loader's contract).
template <class T>
bool failed_properly(const Result<T>& r, std::string_view name) {
  if (r.ok()) return false;
  const std::string& m = r.error().message;
  if (m.empty() || m.compare(0, name.size(), name) != 0) broken("the error does not start with the file's name: " + m);
  return true;
}

inline bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// A loaded mesh is valid (validate_mesh), non-empty, finite, with a unit normal per vertex.
inline void check_mesh(const Mesh& m) {
  if (const Result<void> ok = validate_mesh(m); !ok) broken("loaded mesh is invalid: " + ok.error().message);
  if (m.triangles.empty()) broken("loaded mesh has no triangles");
  if (m.normals.size() != m.positions.size()) broken("loaded mesh lacks normals");
  for (size_t i = 0; i < m.positions.size(); ++i) {
    if (!finite(m.positions[i]) || !finite(m.normals[i])) broken("loaded mesh has a non-finite position or normal");
    if (std::fabs(m.normals[i].norm() - 1.0f) > 1e-3f) broken("loaded mesh has a normal that is not of unit length");
  }
}

}  // namespace palpebra::fuzz

#ifdef PALPEBRA_FUZZ_NO_MAIN
#define PALPEBRA_FUZZ_TARGET(format) bool palpebra::fuzz::load_##format(const uint8_t* data, size_t size)
#else
#define PALPEBRA_FUZZ_TARGET(format)                                                  \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {         \
    palpebra::fuzz::load_##format(data, size);                                      \
    return 0;                                                                       \
  }                                                                                 \
  bool palpebra::fuzz::load_##format(const uint8_t* data, size_t size)
#endif
