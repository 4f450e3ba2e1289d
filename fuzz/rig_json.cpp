// libFuzzer target: the rig JSON (palpebra/io/rig_file.hpp parse_rig_json),
// read against a 64-vertex mesh (the seeds declare "vertices": 64): vertices
// 0-31 on a 12 mm sphere around (32, 0, 0) (the left eye), 32-63 around
// (-32, 0, 0), so the eyeball-fits-the-mesh check can pass.
#include <cmath>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "palpebra/io/rig_file.hpp"

PALPEBRA_FUZZ_TARGET(rig_json) {
  using namespace palpebra;
  static const Mesh mesh = [] {
    Mesh m;
    for (int i = 0; i < 64; ++i) {
      const double a = 0.7 * i, b = 0.3 + 0.09 * (i % 32);  // spread over the sphere
      const float cx = i < 32 ? 32.0f : -32.0f;
      m.positions.emplace_back(cx + float(12 * std::sin(b) * std::cos(a)), float(12 * std::sin(b) * std::sin(a)),
                               float(12 * std::cos(b)));
    }
    return m;
  }();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Result<HeadRig> r = io::parse_rig_json(text, "fuzz.json", mesh, fuzz::limits());
  if (fuzz::failed_properly(r, "fuzz.json")) return false;
  for (const EyeRig& e : r->eyes) {
    for (const auto* list : {&e.eyeball.vertices, &e.upper_margin, &e.lower_margin, &e.upper_crease})
      for (uint32_t v : *list)
        if (v >= mesh.positions.size()) fuzz::broken("rig vertex index out of range");
    if (!fuzz::finite(e.eyeball.centre) || !fuzz::finite(e.eyeball.primary_direction) || !fuzz::finite(e.eyeball.up))
      fuzz::broken("rig has a non-finite vector");
  }
  return true;
}
