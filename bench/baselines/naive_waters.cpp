// BASELINE: Waters' muscles over every vertex, as geoface does (see naive_waters.hpp).
#include "baselines/naive_waters.hpp"

namespace palpebra {

Result<NaiveWaters> make_naive_waters(const Head& head) {
  auto engine = EyelidEngine::create(head, LidMethod::waters_linear);
  if (!engine) return engine.error();
  return make_naive_waters(*engine);
}

Result<NaiveWaters> make_naive_waters(const EyelidEngine& engine) {
  if (engine.method() != LidMethod::waters_linear)
    return Error{std::string("naive-waters: expected a waters-linear engine, got ") + lid_method_name(engine.method())};
  NaiveWaters w;
  for (Side side : {Side::left, Side::right}) {
    const PlacedLidMuscles placed = engine.placed_lid_muscles(side);
    if (!placed.upper_linear || !placed.lower_linear) return Error{"naive-waters: the engine placed no linear lid muscles"};
    w.muscles[size_t(side)] = {*placed.upper_linear, *placed.lower_linear};
  }
  return w;
}

void apply_naive_waters(const NaiveWaters& w, const Mesh& rest, const std::array<std::array<double, 2>, 2>& k,
                        Mesh& out) {
  const size_t n = rest.positions.size();
  for (size_t v = 0; v < n; ++v) out.positions[v] = rest.positions[v];
  for (int e = 0; e < 2; ++e)
    for (int lid = 0; lid < 2; ++lid) {
      const LinearMuscle& m = w.muscles[e][lid];
      // The lower lid's muscle pulls down: its contraction is negated so that
      // positive k lifts either lid (as in waters_linear_lids.cpp).
      const double kk = lid == 0 ? k[e][0] : -k[e][1];
      for (size_t v = 0; v < n; ++v) out.positions[v] += m.displacement(rest.positions[v], kk);  // thesis eq. 3.1
    }
  compute_normals(out);
}

}  // namespace palpebra
