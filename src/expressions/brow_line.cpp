// Finding the brow's landmarks on the skin (see brow_line.hpp).
#include "palpebra/expressions/brow_line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "skin_vertices.hpp"

namespace palpebra {

std::string_view brow_source_name(BrowSource s) { return s == BrowSource::detected ? "detected" : "formula"; }

namespace {

constexpr float kNoSkin = -std::numeric_limits<float>::infinity();
constexpr float kStepMm = 0.5f;         // profile sampling along y
constexpr float kInsideMm = 1.5f;       // the front-most point must be this far inside the window
constexpr float kMinBulgeMm = 0.3f;     // a ridge stands this far before the window's ends (or their chord)
constexpr float kFormulaRadii = 1.55f;  // the fallback height above the eye centre, in globe radii

struct LocalTriangle {
  Vec3 a, b, c;
  float x_lo, x_hi, y_lo, y_hi;
};

// The skin triangles in the face frame.
struct Skin {
  std::vector<LocalTriangle> triangles;

  // The front-most skin (largest z) on the line (x, y, ·), or kNoSkin.
  float front_z(const std::vector<const LocalTriangle*>& column, float x, float y) const {
    float best = kNoSkin;
    for (const LocalTriangle* t : column) {
      if (y < t->y_lo || y > t->y_hi) continue;
      const float x0 = t->a.x(), y0 = t->a.y(), x1 = t->b.x(), y1 = t->b.y(), x2 = t->c.x(), y2 = t->c.y();
      const float d = (y1 - y2) * (x0 - x2) + (x2 - x1) * (y0 - y2);
      if (std::abs(d) < 1e-9f) continue;
      const float l0 = ((y1 - y2) * (x - x2) + (x2 - x1) * (y - y2)) / d;
      const float l1 = ((y2 - y0) * (x - x2) + (x0 - x2) * (y - y2)) / d;
      const float l2 = 1 - l0 - l1;
      if (l0 < 0 || l1 < 0 || l2 < 0) continue;
      best = std::max(best, l0 * t->a.z() + l1 * t->b.z() + l2 * t->c.z());
    }
    return best;
  }
  std::vector<const LocalTriangle*> column(float x, float y_lo, float y_hi) const {
    std::vector<const LocalTriangle*> out;
    for (const LocalTriangle& t : triangles)
      if (t.x_lo <= x && x <= t.x_hi && t.y_hi >= y_lo && t.y_lo <= y_hi) out.push_back(&t);
    return out;
  }
};

// The ridge's height in the column at face-frame x over [y_lo, y_hi]: the
// front-most point inside the window (standing kMinBulgeMm before both ends),
// else the most convex; nothing when neither is found (or no skin lies under
// most of the window).
struct Ridge {
  bool found = false;
  float y = 0, z = 0;
};
Ridge ridge_in_column(const Skin& skin, float x, float y_lo, float y_hi) {
  const auto col = skin.column(x, y_lo, y_hi);
  std::vector<float> ys, zs;
  for (float y = y_lo; y <= y_hi + 1e-4f; y += kStepMm) {
    const float z = skin.front_z(col, x, y);
    if (z == kNoSkin) continue;
    ys.push_back(y);
    zs.push_back(z);
  }
  Ridge r;
  const size_t n = ys.size();
  // Holes (or a window too short): not a profile to judge.
  if (n < 5 || n < size_t(0.8f * (y_hi - y_lo) / kStepMm)) return r;
  const size_t front = size_t(std::max_element(zs.begin(), zs.end()) - zs.begin());
  if (ys[front] - ys.front() >= kInsideMm && ys.back() - ys[front] >= kInsideMm &&
      zs[front] - std::max(zs.front(), zs.back()) >= kMinBulgeMm) {
    r.found = true, r.y = ys[front], r.z = zs[front];
    return r;
  }
  // Most convex: furthest in front of the chord between the window's ends.
  float best = kMinBulgeMm;
  for (size_t i = 1; i + 1 < n; ++i) {
    const float t = (ys[i] - ys.front()) / (ys.back() - ys.front());
    const float bulge = zs[i] - ((1 - t) * zs.front() + t * zs.back());
    if (bulge > best) best = bulge, r.found = true, r.y = ys[i], r.z = zs[i];
  }
  return r;
}

}  // namespace

Result<std::array<BrowLine, 2>> find_brow_lines(const Head& head, const FaceFrame& frame) {
  Skin skin;
  const std::vector<uint8_t> mask = detail::skin_vertex_mask(head);
  const Mesh& mesh = head.mesh;
  for (const Triangle& t : mesh.triangles) {
    if (t[0] >= mask.size() || t[1] >= mask.size() || t[2] >= mask.size()) continue;
    if (!mask[t[0]] || !mask[t[1]] || !mask[t[2]]) continue;
    LocalTriangle l{frame.to_local(mesh.positions[t[0]]), frame.to_local(mesh.positions[t[1]]),
                    frame.to_local(mesh.positions[t[2]]), 0, 0, 0, 0};
    l.x_lo = std::min({l.a.x(), l.b.x(), l.c.x()}), l.x_hi = std::max({l.a.x(), l.b.x(), l.c.x()});
    l.y_lo = std::min({l.a.y(), l.b.y(), l.c.y()}), l.y_hi = std::max({l.a.y(), l.b.y(), l.c.y()});
    skin.triangles.push_back(l);
  }
  if (skin.triangles.empty()) return Error{"brow line: the head has no skin triangles"};

  std::array<BrowLine, 2> out;
  for (Side side : {Side::left, Side::right}) {
    const EyeRig& eye = head.rig[side];
    if (eye.upper_margin.size() < 2 || !(eye.eyeball.radius_mm > 0.5f))
      return Error{std::string("brow line, ") + side_name(side) + " side: the rig's eye has no upper margin or no radius"};
    BrowLine& line = out[size_t(side)];
    const float s = side == Side::left ? 1.f : -1.f;
    const Vec3 c = frame.to_local(eye.eyeball.centre);
    const float r = eye.eyeball.radius_mm, h = std::abs(c.x());
    const Vec3 mc = frame.to_local(mesh.positions[eye.medial_canthus()]);
    const Vec3 lc = frame.to_local(mesh.positions[eye.lateral_canthus()]);
    const Vec3 um = frame.to_local(margin_midpoint(mesh, eye, true).at(mesh.positions));
    const float y_lo = um.y() + 0.35f * r, y_hi = c.y() + 3.f * r;
    const float formula_y = c.y() + kFormulaRadii * r;

    // Columns from the canthi when they are sane (see the header).
    const float mx = s * mc.x(), lx = s * lc.x();
    line.from_canthi = mx > 0 && mx < h && lx > h && std::abs(mc.y() - c.y()) < r && std::abs(lc.y() - c.y()) < r;
    const float x_medial = line.from_canthi ? mx : 0.45f * h;

    auto point = [&](float x, BrowPoint& p) {
      const Ridge rd = y_hi > y_lo ? ridge_in_column(skin, s * x, y_lo, y_hi) : Ridge{};
      p.source = rd.found ? BrowSource::detected : BrowSource::formula;
      p.local = Vec3(s * x, rd.found ? rd.y : formula_y, rd.z);
      return rd.found;
    };
    point(x_medial, line.medial);
    point(h, line.middle);

    // The tail: outward from the lateral canthus, in 1 mm steps, toward the
    // line from the ala (on the medial head's vertical, at C.y − 3R) through
    // the lateral canthus, while the ridge is found, stays within 0.75 R of the
    // middle's height and no more than 0.75 R behind the lateral canthus.
    bool tail_found = false;
    if (line.from_canthi) {
      const float ya = c.y() - 3.f * r;
      const float slope = (lx - x_medial) / (lc.y() - ya);  // dx per mm of height along the ala-canthus line
      for (float x = lx + 1.f; x <= lx + 3.f * r; x += 1.f) {
        BrowPoint p;
        if (!point(x, p) || std::abs(p.local.y() - line.middle.local.y()) > 0.75f * r) break;
        // Still on the front of the face: the tail overlies the lateral orbital
        // rim, not the side of the head behind it.
        if (p.local.z() < lc.z() - 0.75f * r) break;
        const float x_line = lx + slope * (p.local.y() - lc.y());
        if (x > x_line) break;
        line.tail = p, tail_found = true;
      }
    }
    if (!tail_found) point(1.35f * h, line.tail);

    // Points that fell back to the formula: their z from the front-most skin there.
    for (BrowPoint* p : {&line.medial, &line.middle, &line.tail}) {
      if (p->source == BrowSource::detected) continue;
      const auto col = skin.column(p->local.x(), p->local.y(), p->local.y());
      const float z = skin.front_z(col, p->local.x(), p->local.y());
      if (z == kNoSkin)
        return Error{std::string("brow line, ") + side_name(side) + " side: no skin at face-frame x " +
                     std::to_string(p->local.x()) + " mm, y " + std::to_string(p->local.y()) + " mm"};
      p->local.z() = z;
    }
  }
  return out;
}

}  // namespace palpebra
