// The ARKit eye shapes from the eyelid engine: one pose per shape, minus rest,
// the eyeballs left at rest (see palpebra/shapes/eye_shape_set.hpp).
#include "palpebra/shapes/eye_shape_set.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace palpebra {

std::optional<ShapeSetKind> shape_set_kind_from_name(std::string_view s) {
  if (s == "eyes") return ShapeSetKind::eyes;
  if (s == "eyes+brows") return ShapeSetKind::eyes_and_brows;
  return std::nullopt;
}

const char* shape_set_kind_name(ShapeSetKind k) { return k == ShapeSetKind::eyes ? "eyes" : "eyes+brows"; }

namespace {

Result<void> clamp_angle(double& value, double limit, const char* field, const char* limit_name,
                         std::vector<std::string>* warnings) {
  if (!std::isfinite(value) || !(value > 0)) {
    std::ostringstream m;
    m << field << ": expected an angle > 0 degrees, got " << value;
    return Error{m.str()};
  }
  if (value > limit) {
    if (warnings) {
      std::ostringstream m;
      m << field << " " << value << " deg is beyond the eye's range; clamped to " << limit << " deg (limit " << limit_name
        << ")";
      warnings->push_back(m.str());
    }
    value = limit;
  }
  return {};
}

const char* side_suffix(Side s) { return s == Side::left ? "Left" : "Right"; }

}  // namespace

Result<LookAngles> clamp_look_angles(const LookAngles& angles, const GazeLimits& limits,
                                     std::vector<std::string>* warnings) {
  LookAngles a = angles;
  if (auto r = clamp_angle(a.up_deg, limits.up_deg, "look_up_deg", "up_deg", warnings); !r) return r.error();
  if (auto r = clamp_angle(a.down_deg, limits.down_deg, "look_down_deg", "down_deg", warnings); !r) return r.error();
  if (auto r = clamp_angle(a.in_deg, limits.horizontal_deg, "look_in_deg", "horizontal_deg", warnings); !r) return r.error();
  if (auto r = clamp_angle(a.out_deg, limits.horizontal_deg, "look_out_deg", "horizontal_deg", warnings); !r)
    return r.error();
  return a;
}

std::vector<ShapeDefinition> shape_definitions(ShapeSetKind kind, const LookAngles& angles) {
  using K = ShapeDefinition::Kind;
  std::vector<ShapeDefinition> out;
  const auto per_side = [&](K k, const char* stem, auto&& set_state) {
    for (Side s : {Side::left, Side::right}) {
      ShapeDefinition d;
      d.name = std::string(stem) + side_suffix(s);
      d.kind = k;
      d.side = s;
      set_state(d, s);
      out.push_back(std::move(d));
    }
  };
  // The left eye (+X) looks in toward -X (yaw < 0); the right eye in toward +X.
  const auto toward_nose = [](Side s) { return s == Side::left ? -1.0 : 1.0; };
  per_side(K::blink, "eyeBlink", [](ShapeDefinition& d, Side s) { d.state.blink[size_t(s)] = 1; });
  per_side(K::look_down, "eyeLookDown", [&](ShapeDefinition& d, Side s) {
    d.angle_deg = angles.down_deg;
    d.state.gaze[s].pitch_deg = -angles.down_deg;
  });
  per_side(K::look_in, "eyeLookIn", [&](ShapeDefinition& d, Side s) {
    d.angle_deg = angles.in_deg;
    d.state.gaze[s].yaw_deg = toward_nose(s) * angles.in_deg;
  });
  per_side(K::look_out, "eyeLookOut", [&](ShapeDefinition& d, Side s) {
    d.angle_deg = angles.out_deg;
    d.state.gaze[s].yaw_deg = -toward_nose(s) * angles.out_deg;
  });
  per_side(K::look_up, "eyeLookUp", [&](ShapeDefinition& d, Side s) {
    d.angle_deg = angles.up_deg;
    d.state.gaze[s].pitch_deg = angles.up_deg;
  });
  per_side(K::squint, "eyeSquint", [](ShapeDefinition& d, Side s) { d.state.expression.at(ActionUnit::au7, s) = 1; });
  per_side(K::wide, "eyeWide", [](ShapeDefinition& d, Side s) { d.state.expression.at(ActionUnit::au5, s) = 1; });
  if (kind == ShapeSetKind::eyes_and_brows) {
    ShapeDefinition inner;
    inner.name = "browInnerUp";
    inner.kind = K::brow_inner_up;
    inner.state.expression.set(ActionUnit::au1, 1);
    out.push_back(std::move(inner));
    per_side(K::brow_down, "browDown", [](ShapeDefinition& d, Side s) { d.state.expression.at(ActionUnit::au4, s) = 1; });
    per_side(K::brow_outer_up, "browOuterUp",
             [](ShapeDefinition& d, Side s) { d.state.expression.at(ActionUnit::au2, s) = 1; });
    per_side(K::cheek_squint, "cheekSquint",
             [](ShapeDefinition& d, Side s) { d.state.expression.at(ActionUnit::au6, s) = 1; });
  }
  return out;
}

const EyeShape* EyeShapeSet::find(std::string_view name) const {
  for (const EyeShape& s : shapes)
    if (s.definition.name == name) return &s;
  return nullptr;
}

Result<EyeShapeSet> make_eye_shape_set(const EyelidEngine& engine, ShapeSetKind kind, const LookAngles& angles) {
  for (double a : {angles.up_deg, angles.down_deg, angles.in_deg, angles.out_deg})
    if (!std::isfinite(a) || !(a > 0)) return Error{"shape angles: expected finite angles > 0 degrees"};
  if (kind == ShapeSetKind::eyes_and_brows)
    if (Result<void> av = engine.expressions_available(); !av)
      return Error{"--set eyes+brows: the brow and cheek shapes need the face muscles, which could not be placed: " +
                   av.error().message};
  const Head& head = engine.head();
  const Mesh& rest = head.mesh;
  EyeShapeSet set;
  set.kind = kind;
  set.angles = angles;
  std::vector<char> is_eye(rest.vertex_count(), 0);
  for (int e = 0; e < 2; ++e) {
    set.eye_vertices[size_t(e)] = head.rig.eyes[size_t(e)].eyeball.vertices;
    std::sort(set.eye_vertices[size_t(e)].begin(), set.eye_vertices[size_t(e)].end());
    for (uint32_t v : set.eye_vertices[size_t(e)]) is_eye[v] = 1;
  }
  const std::vector<uint32_t>& touched = engine.touched_vertices();
  Mesh posed = rest;
  for (ShapeDefinition& def : shape_definitions(kind, angles)) {
    if (Result<LidState> ok = validate_lid_state(def.state); !ok) return Error{def.name + ": " + ok.error().message};
    engine.pose(def.state, posed);
    EyeShape shape;
    for (uint32_t v : touched) {
      if (is_eye[v]) continue;
      const Vec3 d = posed.positions[v] - rest.positions[v];
      if (double(d.norm()) > kShapeDeltaEpsilonMm) {
        shape.vertices.push_back(v);
        shape.deltas.push_back(d);
      }
    }
    // Back to rest for the next shape (pose writes only what it moves).
    for (uint32_t v : touched) {
      posed.positions[v] = rest.positions[v];
      if (!posed.normals.empty()) posed.normals[v] = rest.normals[v];
    }
    shape.definition = std::move(def);
    set.shapes.push_back(std::move(shape));
  }
  return set;
}

std::vector<double> arkit_weights(const EyeShapeSet& set, const LidState& state) {
  using K = ShapeDefinition::Kind;
  std::vector<double> w(set.shapes.size(), 0.0);
  const auto clamp01 = [](double x) { return std::clamp(x, 0.0, 1.0); };
  for (size_t k = 0; k < set.shapes.size(); ++k) {
    const ShapeDefinition& d = set.shapes[k].definition;
    if (!d.side || !d.drivers.empty()) continue;
    const Side s = *d.side;
    const EyeAngles& a = state.gaze[s];
    const double nose = s == Side::left ? -1.0 : 1.0;  // the sign of yaw toward the nose
    switch (d.kind) {
      case K::blink: w[k] = clamp01(state.blink[size_t(s)]); break;
      case K::look_up: w[k] = clamp01(a.pitch_deg / d.angle_deg); break;
      case K::look_down: w[k] = clamp01(-a.pitch_deg / d.angle_deg); break;
      case K::look_in: w[k] = clamp01(nose * a.yaw_deg / d.angle_deg); break;
      case K::look_out: w[k] = clamp01(-nose * a.yaw_deg / d.angle_deg); break;
      default: break;
    }
  }
  // Correctives, from the base weights above.
  const auto weight_of = [&](const std::string& name) {
    for (size_t k = 0; k < set.shapes.size(); ++k)
      if (set.shapes[k].definition.name == name) return w[k];
    return 0.0;
  };
  for (size_t k = 0; k < set.shapes.size(); ++k) {
    const ShapeDefinition& d = set.shapes[k].definition;
    if (d.kind == K::in_between && d.drivers.size() == 1) {
      w[k] = std::max(0.0, 1.0 - std::fabs(2.0 * weight_of(d.drivers[0]) - 1.0));
    } else if (d.kind == K::combination && d.drivers.size() == 2) {
      w[k] = weight_of(d.drivers[0]) * weight_of(d.drivers[1]);
    }
  }
  return w;
}

void blend_shapes(const EyeShapeSet& set, const std::vector<double>& weights, Mesh& out) {
  for (size_t k = 0; k < set.shapes.size() && k < weights.size(); ++k) {
    if (weights[k] == 0) continue;
    const EyeShape& s = set.shapes[k];
    const float w = float(weights[k]);
    for (size_t i = 0; i < s.vertices.size(); ++i) out.positions[s.vertices[i]] += w * s.deltas[i];
  }
}

}  // namespace palpebra
