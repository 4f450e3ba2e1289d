// In-between and combination correctives where the linear blend misses the
// engine (shapes/correctives.hpp).
#include "palpebra/shapes/correctives.hpp"

#include <algorithm>
#include <set>

namespace palpebra {

namespace {

// The state halfway to a base shape's (half the blink, half the angle).
LidState halfway(const LidState& s) {
  LidState h = s;
  for (int e = 0; e < 2; ++e) {
    h.gaze.eye[size_t(e)].yaw_deg *= 0.5;
    h.gaze.eye[size_t(e)].pitch_deg *= 0.5;
    h.blink[size_t(e)] *= 0.5;
  }
  return h;
}

}  // namespace

std::vector<std::string> add_correctives(const EyelidEngine& engine, EyeShapeSet& set, double threshold_mm) {
  using K = ShapeDefinition::Kind;
  const Mesh& rest = engine.head().mesh;
  std::set<uint32_t> eyes(set.eye_vertices[0].begin(), set.eye_vertices[0].end());
  eyes.insert(set.eye_vertices[1].begin(), set.eye_vertices[1].end());
  // What the residual is compared over: every vertex the engine or a shape moves, but the eyes'.
  std::set<uint32_t> moved(engine.touched_vertices().begin(), engine.touched_vertices().end());
  for (const EyeShape& s : set.shapes) moved.insert(s.vertices.begin(), s.vertices.end());
  std::vector<uint32_t> compared;
  for (uint32_t v : moved)
    if (!eyes.count(v)) compared.push_back(v);

  struct Case {
    ShapeDefinition definition;
  };
  std::vector<Case> cases;
  for (Side side : {Side::left, Side::right}) {
    const EyeShape* blink = nullptr;
    std::vector<const EyeShape*> looks;
    for (const EyeShape& s : set.shapes) {
      if (s.definition.side != side || !s.definition.drivers.empty()) continue;
      if (s.definition.kind == K::blink) blink = &s;
      if (s.definition.kind == K::look_up || s.definition.kind == K::look_down || s.definition.kind == K::look_in ||
          s.definition.kind == K::look_out)
        looks.push_back(&s);
    }
    std::vector<const EyeShape*> bases = looks;
    if (blink) bases.insert(bases.begin(), blink);
    for (const EyeShape* b : bases) {
      Case c;
      c.definition.name = b->definition.name + "_50";
      c.definition.kind = K::in_between;
      c.definition.side = side;
      c.definition.state = halfway(b->definition.state);
      c.definition.drivers = {b->definition.name};
      cases.push_back(c);
    }
    if (blink)
      for (const EyeShape* l : looks) {
        Case c;
        c.definition.name = blink->definition.name + "_" + l->definition.name;
        c.definition.kind = K::combination;
        c.definition.side = side;
        c.definition.state = l->definition.state;
        c.definition.state.blink = blink->definition.state.blink;
        c.definition.drivers = {blink->definition.name, l->definition.name};
        cases.push_back(c);
      }
  }
  // Each residual against the base shapes only (so the correctives do not
  // depend on one another's order).
  const EyeShapeSet base = set;
  std::vector<std::string> added;
  Mesh posed = rest, blended = rest;
  for (Case& c : cases) {
    engine.pose(c.definition.state, posed);
    blend_shapes(base, arkit_weights(base, c.definition.state), blended);
    EyeShape shape;
    double worst = 0;
    for (uint32_t v : compared) {
      const Vec3 r = posed.positions[v] - blended.positions[v];
      worst = std::max(worst, double(r.norm()));
      if (double(r.norm()) > kShapeDeltaEpsilonMm) {
        shape.vertices.push_back(v);
        shape.deltas.push_back(r);
      }
    }
    for (uint32_t v : engine.touched_vertices()) posed.positions[v] = rest.positions[v];
    for (const EyeShape& s : base.shapes)
      for (uint32_t v : s.vertices) blended.positions[v] = rest.positions[v];
    if (!(worst > threshold_mm)) continue;
    shape.definition = std::move(c.definition);
    added.push_back(shape.definition.name);
    set.shapes.push_back(std::move(shape));
  }
  return added;
}

}  // namespace palpebra
