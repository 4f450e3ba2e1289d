// Automatic rigging: eyeballs, lid openings, attached parts.
#include "palpebra/auto_rig/auto_rig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "palpebra/geometry/sphere_fit.hpp"
#include "palpebra/geometry/topology.hpp"
#include "palpebra/auto_rig/eyeball_detection.hpp"
#include "palpebra/auto_rig/globe_profile_measurement.hpp"
#include "palpebra/auto_rig/iris_aperture.hpp"
#include "palpebra/auto_rig/lid_opening_detection.hpp"
#include "palpebra/auto_rig/part_classification.hpp"

namespace palpebra {

namespace {

bool is_attached_kind(const Part& p) {
  if (p.kind == PartKind::lashes || p.kind == PartKind::lid_margin || p.kind == PartKind::canthal) return true;
  if (p.kind != PartKind::other) return false;
  if (p.name == kLidAttachmentPartName) return true;
  std::string n;
  for (char c : p.name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* key : {"occlusion", "lacrimal", "tear", "blend", "caruncle", "socket"})
    if (n.find(key) != std::string::npos) return true;
  return false;
}

// Parts around the lids lie within the orbit: within this distance of an eye's
// centre, 12 mm beyond the globe's outermost surface (its measured profile's
// largest radius, when it has one).
float attachment_reach_mm(const Eyeball& e) {
  return std::max(e.radius_mm, e.profile ? e.profile->max_radius_mm() : 0.f) + 12.f;
}

// Per vertex: 1 where it is in a canthal part (kind canthal) whose connected
// component also holds skin (an eye socket joined to the face): such tissue
// moves as the lid skin does and is not bound to the margins.
std::vector<char> canthal_joined_to_skin(const Mesh& mesh) {
  const Components comps = connected_components(mesh);
  std::vector<char> has_skin(comps.count, 0), out(mesh.vertex_count(), 0);
  for (size_t f = 0; f < mesh.triangle_count(); ++f) {
    const uint16_t p = mesh.part_of(f);
    if (p < mesh.parts.size() && mesh.parts[p].kind == PartKind::skin) has_skin[comps.component[mesh.triangles[f][0]]] = 1;
  }
  for (size_t f = 0; f < mesh.triangle_count(); ++f) {
    const uint16_t p = mesh.part_of(f);
    if (p < mesh.parts.size() && mesh.parts[p].kind == PartKind::canthal)
      for (uint32_t v : mesh.triangles[f]) out[v] = has_skin[comps.component[v]];
  }
  return out;
}

// Binds each vertex of attached parts near an eye to the nearest margin vertex;
// those of canthal parts are listed in the eye's `canthal` too.
void bind_attached(const Mesh& mesh, HeadRig& rig) {
  std::vector<char> attached(mesh.positions.size(), 0), eyeball(mesh.positions.size(), 0),
      canthal(mesh.positions.size(), 0);
  const std::vector<char> joined = canthal_joined_to_skin(mesh);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const uint16_t p = mesh.part_of(f);
    if (p < mesh.parts.size() && is_attached_kind(mesh.parts[p]))
      for (uint32_t v : mesh.triangles[f])
        if (!joined[v]) attached[v] = 1, canthal[v] = canthal[v] || mesh.parts[p].kind == PartKind::canthal;
  }
  for (const EyeRig& e : rig.eyes)
    for (uint32_t v : e.eyeball.vertices) eyeball[v] = 1;
  for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
    if (!attached[v] || eyeball[v]) continue;
    int best_eye = -1;
    uint32_t best_margin = 0;
    float best_d = std::numeric_limits<float>::infinity();
    for (int i = 0; i < 2; ++i) {
      const EyeRig& e = rig.eyes[i];
      if ((mesh.positions[v] - e.eyeball.centre).norm() > attachment_reach_mm(e.eyeball)) continue;
      for (const auto* margin : {&e.upper_margin, &e.lower_margin})
        for (uint32_t m : *margin) {
          const float d = (mesh.positions[v] - mesh.positions[m]).squaredNorm();
          if (d < best_d) {
            best_d = d;
            best_eye = i;
            best_margin = m;
          }
        }
    }
    if (best_eye >= 0) {
      rig.eyes[best_eye].attached.push_back({v, best_margin});
      if (canthal[v]) rig.eyes[best_eye].canthal.push_back(v);  // in vertex order: sorted
    }
  }
}

float clamp01(float x) { return std::clamp(x, 0.f, 1.f); }

// The confidences of auto_rig.hpp, from the rig and the working mesh (its part
// kinds by name or by geometry).
void fill_confidences(const Mesh& mesh, const HeadRig& rig, bool by_geometry, RigReport& r) {
  const size_t nv = mesh.vertex_count();
  enum Cls : uint8_t { none, skin, eyeball, lashes, attachment, teeth, other };
  std::vector<uint8_t> cls(nv, none);
  std::vector<char> front_kind(nv, 0), sclera_kind(nv, 0);
  const std::vector<char> joined = canthal_joined_to_skin(mesh);  // socket lining: moves as skin
  for (size_t f = 0; f < mesh.triangle_count(); ++f) {
    const uint16_t p = mesh.part_of(f);
    const Part part = p < mesh.parts.size() ? mesh.parts[p] : Part{"", PartKind::other};
    Cls c = other;
    if (part.kind == PartKind::skin || (part.kind == PartKind::canthal && joined[mesh.triangles[f][0]])) c = skin;
    else if (part.kind == PartKind::lashes) c = lashes;
    else if (is_attached_kind(part)) c = attachment;
    else if (part.kind == PartKind::teeth) c = teeth;
    for (uint32_t v : mesh.triangles[f]) {
      if (cls[v] == none || c < cls[v]) cls[v] = c;
      if (part.kind == PartKind::iris || part.kind == PartKind::cornea || part.kind == PartKind::pupil) front_kind[v] = 1;
      if (part.kind == PartKind::sclera) sclera_kind[v] = 1;
    }
  }
  for (const EyeRig& e : rig.eyes)
    for (uint32_t v : e.eyeball.vertices) cls[v] = eyeball;
  std::vector<char> bound(nv, 0);
  for (const EyeRig& e : rig.eyes)
    for (auto [v, m] : e.attached) bound[v] = 1;
  const Components comps = connected_components(mesh);

  // Pairing: radii, mirror placement about the skin's mid-plane, spacing.
  const Eyeball& L = rig.eyes[0].eyeball;
  const Eyeball& R = rig.eyes[1].eyeball;
  {
    const float mean_r = 0.5f * (L.radius_mm + R.radius_mm);
    const float radii = clamp01(1.f - std::abs(L.radius_mm - R.radius_mm) / (0.05f * mean_r));
    const float dist = (L.centre - R.centre).norm();
    const Vec3 x = (L.centre - R.centre) / std::max(dist, 1e-6f);
    Vec3 centroid = Vec3::Zero();
    size_t n = 0;
    for (uint32_t v = 0; v < nv; ++v)
      if (cls[v] == skin) centroid += mesh.positions[v], ++n;
    if (n == 0)
      for (uint32_t v = 0; v < nv; ++v) centroid += mesh.positions[v], ++n;
    centroid /= float(std::max<size_t>(n, 1));
    const float off_plane = std::abs((0.5f * (L.centre + R.centre) - centroid).dot(x));
    const Vec3 mirrored = R.optical_axis - 2.f * R.optical_axis.dot(x) * x;
    const float angle_deg =
        float(std::acos(std::clamp(double(L.optical_axis.normalized().dot(mirrored.normalized())), -1.0, 1.0)) * 180.0 / kPi);
    const float mirror = clamp01(1.f - off_plane / (0.1f * dist)) * clamp01(1.f - angle_deg / 20.f);
    const float ratio = dist / std::max(mean_r, 1e-6f);
    const float spacing = ratio < 3.f ? clamp01(1.f - (3.f - ratio) / 1.5f) : clamp01(1.f - (ratio - 7.f) / 1.5f);
    r.pairing_confidence = radii * mirror * spacing;
    std::ostringstream note;
    note.setf(std::ios::fixed);
    note.precision(2);
    note << "pairing: radii " << L.radius_mm << " / " << R.radius_mm << " mm, midpoint " << off_plane
         << " mm off the skin's mid-plane, optical axes " << angle_deg << " deg from mirror images, eye distance "
         << dist / std::max(mean_r, 1e-6f) << " radii (confidence " << r.pairing_confidence << ")";
    r.notes.push_back(note.str());
  }
  for (int i = 0; i < 2; ++i) {
    const EyeRig& e = rig.eyes[i];
    const Eyeball& eb = e.eyeball;
    RigReport::Eye& re = r.eyes[i];
    // Posterior sclera about the fitted sphere.
    const bool has_sclera = std::any_of(eb.vertices.begin(), eb.vertices.end(), [&](uint32_t v) { return sclera_kind[v]; });
    double sum = 0;
    size_t n = 0;
    std::vector<uint32_t> pieces;
    for (uint32_t v : eb.vertices) {
      pieces.push_back(comps.component[v]);
      if (has_sclera && !sclera_kind[v]) continue;
      const Vec3 q = mesh.positions[v] - eb.centre;
      if (q.dot(eb.primary_direction) >= 0) continue;
      const double d = double(q.norm()) - eb.radius_mm;
      sum += d * d;
      ++n;
    }
    std::sort(pieces.begin(), pieces.end());
    pieces.erase(std::unique(pieces.begin(), pieces.end()), pieces.end());
    re.posterior_rms_mm = n ? float(std::sqrt(sum / double(n))) : eb.radius_mm;
    re.front_found = pieces.size() > 1 ||
                     std::any_of(eb.vertices.begin(), eb.vertices.end(), [&](uint32_t v) { return front_kind[v]; });
    const float fit = clamp01(1.f - re.posterior_rms_mm / (0.05f * eb.radius_mm));
    re.globe_confidence = fit * (re.front_found ? 1.f : 0.5f) * r.pairing_confidence;
    // Lids: clearance, closed-skin fallback, shape.
    const Vec3 up = (eb.up - eb.up.dot(eb.primary_direction) * eb.primary_direction).normalized();
    auto mean_up = [&](const std::vector<uint32_t>& arc) {
      float s = 0;
      for (uint32_t v : arc) s += (mesh.positions[v] - eb.centre).dot(up);
      return arc.empty() ? 0.f : s / float(arc.size());
    };
    const float width = e.upper_margin.empty() ? 0.f
                                               : (mesh.positions[e.upper_margin.front()] - mesh.positions[e.upper_margin.back()]).norm() / eb.radius_mm;
    const bool shape = mean_up(e.upper_margin) > mean_up(e.lower_margin) && width >= 1.2f && width <= 4.f;
    re.lid_confidence = clamp01(1.f - re.margin_clearance_mm / 3.f) * (re.lid_opening_closed_skin ? 0.5f : 1.f) *
                        (shape ? 1.f : 0.f);
    // Attached parts within reach.
    size_t near = 0, bound_here = 0;
    std::vector<char> mine(nv, 0);
    for (auto [v, m] : e.attached) mine[v] = 1;
    for (uint32_t v = 0; v < nv; ++v)
      if ((cls[v] == lashes || cls[v] == attachment) && (mesh.positions[v] - eb.centre).norm() <= attachment_reach_mm(eb)) {
        ++near;
        bound_here += mine[v] ? 1 : 0;
      }
    re.attached_confidence = near ? float(bound_here) / float(near) : -1.f;
  }
  // Part classes.
  const char* names[] = {"skin", "eyeballs", "lashes", "lid attachments", "teeth", "other"};
  for (int c = skin; c <= other; ++c) {
    RigReport::PartClass pc;
    pc.name = names[c - skin];
    pc.by_geometry = by_geometry;
    size_t ok = 0;
    for (uint32_t v = 0; v < nv; ++v) {
      if (cls[v] != c) continue;
      ++pc.vertices;
      if (c == lashes || c == attachment) ok += bound[v] ? 1 : 0;
      if (c == teeth || c == other)
        ok += (mesh.positions[v] - L.centre).norm() > attachment_reach_mm(L) && (mesh.positions[v] - R.centre).norm() > attachment_reach_mm(R);
    }
    if (pc.vertices > 0) {
      if (c == skin) pc.confidence = std::min(r.eyes[0].lid_confidence, r.eyes[1].lid_confidence);
      else if (c == eyeball) pc.confidence = std::min(r.eyes[0].globe_confidence, r.eyes[1].globe_confidence);
      else pc.confidence = float(ok) / float(pc.vertices);
    }
    r.parts.push_back(pc);
  }
}

}  // namespace

Result<HeadRig> auto_rig(const Mesh& input, RigReport* report) {
  if (input.triangles.empty()) return Error{"the mesh has no triangles"};
  Result<std::array<Eyeball, 2>> eyes = detect_eyeballs(input);
  if (!eyes) return eyes.error();
  HeadRig rig;
  for (int i = 0; i < 2; ++i) rig.eyes[i].eyeball = (*eyes)[i];
  RigReport r;
  // Names when the file has them, geometry when it does not.
  // (With names, geometry still finds lashes and lid attachments left unnamed.)
  const bool named = has_named_skin(input);
  Mesh mesh = classify_parts_by_geometry(input, *eyes, &r.notes, named);
  // Primary position looks straight ahead of the head, not along each globe's
  // optical axis (scans often have eyes turned out a few degrees: ICT's 6.9°).
  // The head's frame comes from the eyes: +X from the right eye to the left,
  // forward from the mean of the detected lines of sight, up = forward × X.
  {
    const Vec3 x = (rig.eyes[0].eyeball.centre - rig.eyes[1].eyeball.centre).normalized();
    Vec3 f = rig.eyes[0].eyeball.primary_direction + rig.eyes[1].eyeball.primary_direction;
    f = (f - f.dot(x) * x).normalized();
    const Vec3 up = f.cross(x).normalized();
    for (EyeRig& e : rig.eyes) {
      // Where the iris points: the axis of its front (a scan's whole inner iris
      // globe has its centroid near the centre, 2.3° off that axis for ICT).
      const IrisAperture iris = measure_iris_aperture(mesh, e.eyeball);
      e.eyeball.optical_axis = iris.found ? iris.axis : e.eyeball.primary_direction.normalized();
      e.eyeball.primary_direction = f;
      e.eyeball.up = up;
    }
    r.notes.push_back("primary gaze: straight ahead of the head, from the mean of both eyes' detected lines of sight");
  }
  // The globe's own shape (scans are rarely a sphere with a corneal cap): the
  // lids rest on, and are kept off, the measured surface.
  for (int i = 0; i < 2; ++i) {
    Eyeball& eb = rig.eyes[i].eyeball;
    Result<GlobeProfileMeasurement> p = measure_globe_profile(mesh, eb);
    if (!p) return Error{std::string(side_name(eb.side)) + " eye: " + p.error().message};
    eb.profile = p->profile;
    r.eyes[i].globe_apex_mm = p->profile.radius_mm.front();
    r.eyes[i].globe_min_radius_mm = p->profile.min_radius_mm();
    r.eyes[i].globe_max_radius_mm = p->profile.max_radius_mm();
    r.eyes[i].globe_azimuthal_spread_mm = p->max_azimuthal_spread_mm;
  }
  r.notes.push_back("globe: each eye turns about the centre of its posterior scleral sphere; its surface is the "
                    "measured radial profile about the optical axis (the outermost shell, largest over azimuths)");
  for (int i = 0; i < 2; ++i) {
    Result<LidOpening> o = detect_lid_opening(mesh, rig.eyes[i].eyeball, rig.eyes[1 - i].eyeball);
    if (!o) return o.error();
    rig.eyes[i].upper_margin = std::move(o->upper_margin);
    rig.eyes[i].lower_margin = std::move(o->lower_margin);
    rig.eyes[i].visible_upper = std::move(o->visible_upper);
    rig.eyes[i].visible_lower = std::move(o->visible_lower);
    if (o->visible_ring > 0)
      r.notes.push_back(std::string(side_name(rig.eyes[i].eyeball.side)) + " visible lid edge: ring " +
                        std::to_string(o->visible_ring) +
                        " outward from the boundary loop (the lash line, or the rim's silhouette); the measurements "
                        "and the blink closure use it");
    r.eyes[i].margin_clearance_mm = o->mean_clearance_mm;
    r.eyes[i].lid_opening_closed_skin = o->closed_skin;
    if (o->closed_skin)
      r.notes.push_back(std::string(side_name(rig.eyes[i].eyeball.side)) +
                        " lid opening: the skin closes over the eye; the opening is the rim of the skin that faces "
                        "away from the globe (less certain than a boundary loop)");
  }
  {
    size_t socket = 0;
    mesh = classify_eye_sockets(mesh, rig.eyeballs(),
                                {{{&rig.eyes[0].upper_margin, &rig.eyes[0].lower_margin},
                                  {&rig.eyes[1].upper_margin, &rig.eyes[1].lower_margin}}},
                                &socket);
    if (socket > 0)
      r.notes.push_back("eye sockets: " + std::to_string(socket) +
                        " skin triangles behind the lid openings (canthal tissue joined to the skin; they move as "
                        "the lid skin does)");
  }
  bind_attached(mesh, rig);
  for (int i = 0; i < 2; ++i) {
    const EyeRig& e = rig.eyes[i];
    std::vector<Vec3> pts;
    for (uint32_t v : e.eyeball.vertices) pts.push_back(mesh.positions[v]);
    r.eyes[i].eyeball_vertices = e.eyeball.vertices.size();
    r.eyes[i].sphere_rms_mm = fit_sphere(pts).rms_residual;
    r.eyes[i].upper_margin_vertices = e.upper_margin.size();
    r.eyes[i].lower_margin_vertices = e.lower_margin.size();
    r.eyes[i].attached_vertices = e.attached.size();
  }
  fill_confidences(mesh, rig, !named, r);
  if (report) *report = std::move(r);
  return rig;
}

}  // namespace palpebra
