// The least outward lift of the blink and look-down shapes that keeps every
// linear blend of them out of the globe (shapes/clearance_lift.hpp).
#include "palpebra/shapes/clearance_lift.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "palpebra/lids/lid_measurements.hpp"

namespace palpebra {

namespace {

constexpr int kSteps = 10;          // the grid 0, 0.1, ..., 1 (blend_clearance.hpp's default)
constexpr int kRounds = 6;
constexpr float kMarginMm = 2e-4f;  // aim a little outside, for float rounding

// A shape's delta per vertex, editable.
std::map<uint32_t, Vec3> as_map(const EyeShape& s) {
  std::map<uint32_t, Vec3> m;
  for (size_t i = 0; i < s.vertices.size(); ++i) m[s.vertices[i]] = s.deltas[i];
  return m;
}

void from_map(EyeShape& s, const std::map<uint32_t, Vec3>& m) {
  s.vertices.clear();
  s.deltas.clear();
  for (const auto& [v, d] : m) {
    s.vertices.push_back(v);
    s.deltas.push_back(d);
  }
}

}  // namespace

ClearanceLift lift_for_clearance(const Head& head, EyeShapeSet& set) {
  ClearanceLift out;
  const Mesh& rest = head.mesh;
  for (Side side : {Side::left, Side::right}) {
    const EyeRig& eye = head.rig[side];
    EyeShape* blink = nullptr;
    EyeShape* down = nullptr;
    for (EyeShape& s : set.shapes)
      if (s.definition.side == side) {
        if (s.definition.kind == ShapeDefinition::Kind::blink) blink = &s;
        if (s.definition.kind == ShapeDefinition::Kind::look_down) down = &s;
      }
    if (!blink || !down) continue;
    std::map<uint32_t, Vec3> b = as_map(*blink), d = as_map(*down);
    const std::map<uint32_t, Vec3> b0 = b, d0 = d;
    // The globe's surface at each look-down weight, and at rest.
    std::vector<EyeballSurface> turned;
    for (int j = 0; j <= kSteps; ++j) {
      EyeAngles a;
      a.pitch_deg = -set.angles.down_deg * double(j) / kSteps;
      turned.push_back(eyeball_surface(eye.eyeball, eye_gaze_direction(eye.eyeball, a)));
    }
    const EyeballSurface at_rest = eyeball_surface(eye.eyeball, eye.eyeball.primary_direction.normalized());
    const std::vector<uint32_t> vertices = clearance_vertices(rest, eye);
    for (uint32_t v : vertices) {
      const Vec3 q0 = rest.positions[v] - eye.eyeball.centre;
      if (!(q0.norm() > 0)) continue;
      const float rest_depth = std::min(0.f, at_rest.signed_distance(q0));
      const auto get = [](const std::map<uint32_t, Vec3>& m, uint32_t k) {
        auto it = m.find(k);
        return it == m.end() ? Vec3(Vec3::Zero()) : it->second;
      };
      // (A vertex no shape moves may still be reached by the cornea as the eye turns.)
      const Vec3 bv = get(b, v), dv = get(d, v);
      // The push: outward along the ray from the centre through the deepest
      // unlifted blend, where the push raises the clearance fastest. (Along
      // the rest position's ray instead, the upper lid's push would point up
      // and reopen the closed eye: 1.9 mm on the built-in head.)
      Vec3 n = q0.normalized();
      float deepest = 0;
      for (int i = 0; i <= kSteps; ++i)
        for (int j = 0; j <= kSteps; ++j) {
          const Vec3 q = q0 + float(i) / kSteps * bv + float(j) / kSteps * dv;
          const float c = turned[size_t(j)].signed_distance(q) - rest_depth;
          if (c < deepest && q.norm() > 0) {
            deepest = c;
            n = q.normalized();
          }
        }
      float beta = 0, delta = 0;
      for (int round = 0; round < kRounds; ++round) {
        const Vec3 bl = bv + beta * n, dl = dv + delta * n;
        float need[kSteps + 1][kSteps + 1];
        bool any = false;
        for (int i = 0; i <= kSteps; ++i)
          for (int j = 0; j <= kSteps; ++j) {
            const float wb = float(i) / kSteps, wd = float(j) / kSteps;
            const float c = turned[size_t(j)].signed_distance(q0 + wb * bl + wd * dl) - rest_depth;
            need[i][j] = kMarginMm - c;
            if (c < 0) any = true;
          }
        if (!any) break;
        out.rounds = std::max(out.rounds, round + 1);
        // What is still missing, on top of the lift so far (see the header).
        float add_delta = 0;
        for (int j = 1; j <= kSteps; ++j) add_delta = std::max(add_delta, need[0][j] * kSteps / float(j));
        float add_beta = 0;
        for (int i = 1; i <= kSteps; ++i)
          for (int j = 0; j <= kSteps; ++j)
            add_beta = std::max(add_beta, (need[i][j] - float(j) / kSteps * add_delta) * kSteps / float(i));
        delta += add_delta;
        beta += add_beta;
      }
      if (beta > 0) b[v] = bv + beta * n;
      if (delta > 0) d[v] = dv + delta * n;
    }
    for (auto [shape, lifted, before] : {std::tuple{blink, &b, &b0}, std::tuple{down, &d, &d0}}) {
      ClearanceLift::Lifted l;
      l.name = shape->definition.name;
      double sum = 0;
      for (const auto& [v, delta] : *lifted) {
        auto it = before->find(v);
        const double lift = double((delta - (it == before->end() ? Vec3(Vec3::Zero()) : it->second)).norm());
        if (lift > 0) {
          ++l.vertices;
          sum += lift * lift;
          l.max_mm = std::max(l.max_mm, lift);
        }
      }
      l.rms_mm = l.vertices ? std::sqrt(sum / double(l.vertices)) : 0.0;
      from_map(*shape, *lifted);
      out.shapes.push_back(l);
    }
  }
  return out;
}

}  // namespace palpebra
