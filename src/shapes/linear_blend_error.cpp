// The engine against the linear blend of its exported shapes, over a grid of
// in-between angles and blink x look combinations (shapes/linear_blend_error.hpp).
#include "palpebra/shapes/linear_blend_error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace palpebra {

namespace {

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string gaze_label(double blink, double yaw, double pitch) {
  std::string l;
  if (blink != 0) l += "blink " + fmt(blink) + ", ";
  if (yaw != 0) l += "yaw " + fmt(yaw) + (pitch != 0 ? ", " : " deg");
  if (pitch != 0) l += "pitch " + fmt(pitch) + " deg";
  if (yaw == 0 && pitch == 0) l += "ahead";
  return l;
}

LidState state_of(double blink, double yaw, double pitch) {
  LidState s;
  s.gaze = Gaze::both(yaw, pitch);
  s.blink = {blink, blink};
  return s;
}

// Sums of squares kept per family, so the family's RMS is over all its vertices.
struct Accumulator {
  double sum_sq = 0;
  size_t count = 0;
};

BlendErrorCase measure(const EyelidEngine& engine, const EyeShapeSet& set, const LidState& state, std::string label,
                       Mesh& posed, Mesh& blended, const std::vector<uint32_t>& compared, Accumulator* acc) {
  const Mesh& rest = engine.head().mesh;
  engine.pose(state, posed);
  blend_shapes(set, arkit_weights(set, state), blended);
  BlendErrorCase c;
  c.label = std::move(label);
  c.state = state;
  double sum = 0;
  for (uint32_t v : compared) {
    const double e = double((posed.positions[v] - blended.positions[v]).norm());
    sum += e * e;
    c.max_mm = std::max(c.max_mm, e);
  }
  c.rms_mm = compared.empty() ? 0.0 : std::sqrt(sum / double(compared.size()));
  if (acc) {
    acc->sum_sq += sum;
    acc->count += compared.size();
  }
  // Back to rest for the next case.
  for (const std::vector<uint32_t>* vs : {&engine.touched_vertices(), &compared})
    for (uint32_t v : *vs) {
      posed.positions[v] = rest.positions[v];
      blended.positions[v] = rest.positions[v];
    }
  return c;
}

// The vertices compared: every vertex the engine or a shape moves, but the eyes'.
std::vector<uint32_t> compared_vertices(const EyelidEngine& engine, const EyeShapeSet& set) {
  std::vector<uint32_t> vs = engine.touched_vertices();
  for (const EyeShape& s : set.shapes) vs.insert(vs.end(), s.vertices.begin(), s.vertices.end());
  std::sort(vs.begin(), vs.end());
  vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
  std::vector<uint32_t> eyes = set.eye_vertices[0];
  eyes.insert(eyes.end(), set.eye_vertices[1].begin(), set.eye_vertices[1].end());
  std::sort(eyes.begin(), eyes.end());
  std::vector<uint32_t> out;
  std::set_difference(vs.begin(), vs.end(), eyes.begin(), eyes.end(), std::back_inserter(out));
  return out;
}

void finish(BlendErrorFamily& f, const Accumulator& acc) {
  f.rms_mm = acc.count ? std::sqrt(acc.sum_sq / double(acc.count)) : 0.0;
  f.max_mm = 0;
  for (const BlendErrorCase& c : f.cases)
    if (c.max_mm >= f.max_mm) {
      if (c.max_mm > f.max_mm || f.worst.empty()) f.worst = c.label;
      f.max_mm = c.max_mm;
    }
}

}  // namespace

BlendErrorCase blend_error_case(const EyelidEngine& engine, const EyeShapeSet& set, const LidState& state,
                                std::string label) {
  Mesh posed = engine.head().mesh, blended = engine.head().mesh;
  return measure(engine, set, state, std::move(label), posed, blended, compared_vertices(engine, set), nullptr);
}

LinearBlendError linear_blend_error(const EyelidEngine& engine, const EyeShapeSet& set) {
  const LookAngles& a = set.angles;
  const std::vector<uint32_t> compared = compared_vertices(engine, set);
  Mesh posed = engine.head().mesh, blended = engine.head().mesh;
  LinearBlendError r;
  // Yaw + turns both eyes toward the head's left: the left eye out, the right
  // eye in; the horizontal steps use the smaller of the two angles, so that
  // neither eye's weight passes 1.
  const double h = std::min(a.in_deg, a.out_deg);
  Accumulator between, combined;
  const auto add = [&](BlendErrorFamily& f, Accumulator& acc, double blink, double yaw, double pitch) {
    f.cases.push_back(
        measure(engine, set, state_of(blink, yaw, pitch), gaze_label(blink, yaw, pitch), posed, blended, compared, &acc));
  };
  for (double f : {0.25, 0.5, 0.75}) {
    add(r.in_between, between, 0, 0, f * a.up_deg);
    add(r.in_between, between, 0, 0, -f * a.down_deg);
    add(r.in_between, between, 0, f * h, 0);
    add(r.in_between, between, 0, -f * h, 0);
  }
  for (double blink : {0.5, 1.0})
    for (double f : {0.5, 1.0}) {
      add(r.combinations, combined, blink, 0, f * a.up_deg);
      add(r.combinations, combined, blink, 0, -f * a.down_deg);
      add(r.combinations, combined, blink, f * h, 0);
      add(r.combinations, combined, blink, -f * h, 0);
    }
  for (double sy : {-1.0, 1.0})
    for (double sp : {-1.0, 1.0})
      add(r.combinations, combined, 0, sy * 0.5 * h, sp > 0 ? 0.5 * a.up_deg : -0.5 * a.down_deg);
  finish(r.in_between, between);
  finish(r.combinations, combined);
  return r;
}

}  // namespace palpebra
