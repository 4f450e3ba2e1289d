// Part classification by geometry (see palpebra/auto_rig/part_classification.hpp).
#include "palpebra/auto_rig/part_classification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "palpebra/geometry/topology.hpp"
#include "palpebra/auto_rig/eyeball_detection.hpp"

namespace palpebra {

namespace {

constexpr float kPupilAngle = 0.21f;  // 12°: a pupil disc is narrower than this about its axis

enum class Class { skin, sclera, iris, cornea, pupil, lashes, lid_attachment, other, named };

struct ComponentInfo {
  std::vector<uint32_t> triangles;
  std::vector<uint32_t> vertices;
  double area = 0;
  int eye = -1;  // the eyeball it belongs to
  PartKind named = PartKind::other;
  Class cls = Class::other;
};

}  // namespace

bool has_named_skin(const Mesh& mesh) {
  if (mesh.parts.empty()) return false;
  std::vector<char> used(mesh.parts.size(), 0);
  for (size_t f = 0; f < mesh.triangle_count(); ++f)
    if (mesh.part_of(f) < used.size()) used[mesh.part_of(f)] = 1;
  for (size_t p = 0; p < mesh.parts.size(); ++p)
    if (used[p] && mesh.parts[p].kind == PartKind::skin) return true;
  return false;
}

Mesh classify_parts_by_geometry(const Mesh& mesh, const std::array<Eyeball, 2>& eyes, std::vector<std::string>* notes,
                                bool attachments_only) {
  const Components comps = connected_components(mesh);
  std::vector<ComponentInfo> info(comps.count);
  for (uint32_t f = 0; f < mesh.triangle_count(); ++f) {
    const Triangle& t = mesh.triangles[f];
    ComponentInfo& c = info[comps.component[t[0]]];
    c.triangles.push_back(f);
    const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], d = mesh.positions[t[2]];
    c.area += 0.5 * double((b - a).cross(d - a).norm());
  }
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) info[comps.component[v]].vertices.push_back(v);
  // Eyeball membership, and kinds named by the file.
  std::vector<int> eye_of(mesh.vertex_count(), -1);
  for (int e = 0; e < 2; ++e)
    for (uint32_t v : eyes[e].vertices)
      if (v < eye_of.size()) eye_of[v] = e;
  for (ComponentInfo& c : info) {
    if (c.triangles.empty()) continue;
    c.eye = eye_of[mesh.triangles[c.triangles.front()][0]];
    std::map<PartKind, size_t> count;
    for (uint32_t f : c.triangles) {
      const uint16_t p = mesh.part_of(f);
      ++count[p < mesh.parts.size() ? mesh.parts[p].kind : PartKind::other];
    }
    for (auto [kind, n] : count)
      if (kind != PartKind::other && 2 * n > c.triangles.size()) c.named = kind;
  }
  // Eyeball pieces: the outermost whole shell of each eye is its sclera.
  for (int e = 0; e < 2; ++e) {
    const Eyeball& eye = eyes[e];
    int sclera = -1;
    float sclera_radius = 0;
    for (size_t i = 0; i < info.size(); ++i) {
      ComponentInfo& c = info[i];
      if (c.eye != e || c.triangles.empty()) continue;
      Vec3 wrap = Vec3::Zero();
      float mean_r = 0, max_r = 0, max_angle = 0;
      for (uint32_t v : c.vertices) {
        const Vec3 q = mesh.positions[v] - eye.centre;
        mean_r += q.norm();
        max_r = std::max(max_r, q.norm());
        if (q.norm() > 0) wrap += q.normalized();
      }
      mean_r /= float(c.vertices.size());
      // A whole shell wraps around the centre; a front cap (a sclera cut at or
      // behind its equator) reaches 80° or more from its axis all round.
      bool whole = wrap.norm() < 0.5f * float(c.vertices.size());
      if (!whole) {
        std::vector<Vec3> points;
        for (uint32_t v : c.vertices) points.push_back(mesh.positions[v]);
        whole = front_cap_reach(points, eye.centre) >= kFrontCapReach;
      }
      if (whole) {
        c.cls = Class::iris;
        if (mean_r > sclera_radius) sclera_radius = mean_r, sclera = int(i);
        continue;
      }
      const Vec3 axis = wrap.normalized();
      for (uint32_t v : c.vertices) {
        const Vec3 q = mesh.positions[v] - eye.centre;
        if (q.norm() > 0) max_angle = std::max(max_angle, std::acos(std::clamp(q.normalized().dot(axis), -1.f, 1.f)));
      }
      c.cls = max_r > eye.radius_mm ? Class::cornea : max_angle < kPupilAngle ? Class::pupil : Class::iris;
    }
    if (sclera >= 0) info[size_t(sclera)].cls = Class::sclera;
  }
  // Skin: the large surfaces among the rest.
  double largest = 0;
  for (const ComponentInfo& c : info)
    if (c.eye < 0) largest = std::max(largest, c.area);
  double skin_area = 0;
  for (ComponentInfo& c : info) {
    if (c.eye >= 0 || c.triangles.empty()) continue;
    if (attachments_only ? c.named == PartKind::skin || c.named == PartKind::lid_margin
                         : c.area >= kSkinAreaShare * largest) {
      c.cls = Class::skin;
      skin_area += c.area;
    }
  }
  // Small pieces rooted at an eye: lashes, or lid attachments lying on the globe.
  for (ComponentInfo& c : info) {
    if (c.eye >= 0 || c.triangles.empty() || c.cls == Class::skin) continue;
    int rooted = -1;
    float reach = 0;
    for (int e = 0; e < 2 && rooted < 0; ++e) {
      float nearest = std::numeric_limits<float>::infinity();
      reach = 0;
      for (uint32_t v : c.vertices) {
        const float off = std::abs((mesh.positions[v] - eyes[e].centre).norm() - eyes[e].radius_mm);
        nearest = std::min(nearest, off);
        reach = std::max(reach, off);
      }
      if (nearest < kRootedMm) rooted = e;
    }
    if (rooted >= 0 && c.area < kSkinAreaShare * skin_area) c.cls = reach > kLashReachMm ? Class::lashes : Class::lid_attachment;
  }
  // Named kinds win; with attachments_only, geometry only says which unnamed
  // pieces are lashes or lid attachments.
  for (ComponentInfo& c : info)
    if (c.named != PartKind::other ||
        (attachments_only && c.cls != Class::lashes && c.cls != Class::lid_attachment))
      c.cls = Class::named;

  Mesh out = mesh;
  if (out.parts.empty()) out.parts.push_back(Part{"default", PartKind::other});
  if (out.triangle_part.size() != out.triangles.size()) out.triangle_part.assign(out.triangles.size(), 0);
  const struct {
    Class cls;
    const char* name;
    PartKind kind;
  } classes[] = {{Class::skin, "skin (by geometry)", PartKind::skin},
                 {Class::sclera, "sclera (by geometry)", PartKind::sclera},
                 {Class::iris, "iris (by geometry)", PartKind::iris},
                 {Class::cornea, "cornea (by geometry)", PartKind::cornea},
                 {Class::pupil, "pupil (by geometry)", PartKind::pupil},
                 {Class::lashes, "lashes (by geometry)", PartKind::lashes},
                 {Class::lid_attachment, kLidAttachmentPartName, PartKind::canthal},
                 {Class::other, "other (by geometry)", PartKind::other}};
  // Room for the new parts: part indices are 16-bit.
  if (out.parts.size() + std::size(classes) > std::numeric_limits<uint16_t>::max()) {
    if (attachments_only) return out;  // keep the names as they are
    out.parts.assign(1, Part{"default", PartKind::other});
    for (ComponentInfo& c : info)
      if (c.cls == Class::named) c.cls = Class::other;
  }
  std::map<Class, size_t> found;
  for (const auto& k : classes) {
    const uint16_t part = out.add_part(k.name, k.kind);
    for (const ComponentInfo& c : info)
      if (c.cls == k.cls && !c.triangles.empty()) {
        ++found[k.cls];
        for (uint32_t f : c.triangles) out.triangle_part[f] = part;
      }
  }
  if (notes && (!attachments_only || found[Class::lashes] + found[Class::lid_attachment] > 0)) {
    std::ostringstream s;
    if (attachments_only)
      s << "parts the names leave unsaid, by geometry: lashes " << found[Class::lashes]
        << ", lid attachments (tear line, occlusion, caruncle) " << found[Class::lid_attachment] << " components";
    else
      s << "parts by geometry (the file names no skin): skin " << found[Class::skin] << ", eyeball pieces "
        << found[Class::sclera] + found[Class::iris] + found[Class::cornea] + found[Class::pupil] << ", lashes "
        << found[Class::lashes] << ", lid attachments (tear line, occlusion, caruncle) " << found[Class::lid_attachment]
        << ", other " << found[Class::other] << " components";
    notes->push_back(s.str());
  }
  return out;
}

}  // namespace palpebra
