// `palpebra rig HEAD`: rig a user's head automatically and save the rig as JSON.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "head_source.hpp"
#include "palpebra/head/auto_rig.hpp"
#include "palpebra/io/atomic_file.hpp"
#include "palpebra/io/rig_file.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_measurements.hpp"
#include "palpebra/lids/lid_method_traits.hpp"
#include "rig_picture.hpp"

namespace palpebra::cli {

namespace {
struct RigOptions {
  HeadOptions head;
  std::string out;
  bool report = false;
};

std::string confidence_text(float c) {
  if (c < 0) return "none found";
  char b[32];
  std::snprintf(b, sizeof b, "confidence %.2f", double(c));
  return b;
}

std::string mm3(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
  return buf;
}

// The lid muscles the muscle methods place on this rig (waters-linear: the
// Waters linear muscles; eye-muscle: the levator and lower-lid retractor; both:
// the orbicularis), so a user can check them. A method that cannot place them
// is a note, not an error: the rig still serves the other methods.
std::array<PlacedLidMuscles, 2> place_muscles(const Head& head, std::vector<std::string>& notes) {
  std::array<PlacedLidMuscles, 2> out;
  for (LidMethod m : lid_moving_methods()) {
    if (!lid_method_traits(m).muscle_field()) continue;  // the methods that place lid muscles
    Result<EyelidEngine> e = EyelidEngine::create(head, m);
    if (!e) {
      notes.push_back(std::string("muscles of ") + lid_method_name(m) + " not placed: " + e.error().message);
      continue;
    }
    for (Side side : {Side::left, Side::right}) {
      const PlacedLidMuscles p = e->placed_lid_muscles(side);
      PlacedLidMuscles& o = out[size_t(side)];
      if (p.upper_linear) o.upper_linear = p.upper_linear;
      if (p.lower_linear) o.lower_linear = p.lower_linear;
      if (p.levator) o.levator = p.levator;
      if (p.lower_retractor) o.lower_retractor = p.lower_retractor;
      if (p.orbicularis && !o.orbicularis) o.orbicularis = p.orbicularis;
    }
  }
  return out;
}

std::string muscle_lines(const PlacedLidMuscles& m) {
  std::string s;
  char buf[512];
  for (const auto& [name, lm] : {std::pair{"upper", &m.upper_linear}, std::pair{"lower", &m.lower_linear}})
    if (*lm) {
      std::snprintf(buf, sizeof buf,
                    "      waters-linear, %s lid: attachment V1 %s -> insertion V2 %s mm, zone %.0f deg, falloff %.1f-%.1f mm\n",
                    name, mm3((*lm)->attachment).c_str(), mm3((*lm)->insertion).c_str(), (*lm)->zone_deg,
                    (*lm)->falloff_start_mm, (*lm)->falloff_finish_mm);
      s += buf;
    }
  if (m.levator || m.lower_retractor) {
    std::snprintf(buf, sizeof buf, "      eye-muscle: levator insertion %s mm, lower-lid retractor insertion %s mm\n",
                  m.levator ? mm3(m.levator->insertion).c_str() : "(none)",
                  m.lower_retractor ? mm3(m.lower_retractor->insertion).c_str() : "(none)");
    s += buf;
  }
  if (m.orbicularis) {
    std::snprintf(buf, sizeof buf, "      orbicularis (closure): centre %s mm, semi-axes %.1f x %.1f mm\n",
                  mm3(m.orbicularis->centre).c_str(), m.orbicularis->semi_x_mm, m.orbicularis->semi_y_mm);
    s += buf;
  }
  return s;
}

std::string summary(const HeadOptions& h, const Mesh& mesh, const HeadRig& rig, const RigReport& r,
                    const std::array<PlacedLidMuscles, 2>& muscles, const std::vector<std::string>& notes) {
  std::ostringstream s;
  s << "rig of " << h.head << ": " << mesh.vertex_count() << " vertices, " << mesh.triangle_count() << " triangles\n";
  for (int i = 0; i < 2; ++i) {
    const EyeRig& e = rig.eyes[i];
    const RigReport::Eye& re = r.eyes[i];
    // Confidences: RigReport (palpebra/head/auto_rig.hpp) says how each is made.
    char buf[768];
    std::snprintf(buf, sizeof buf,
                  "%-5s eye: centre (%.2f, %.2f, %.2f) mm, radius %.2f mm, %zu vertices, sphere RMS %.3f mm, "
                  "posterior RMS %.3f mm, %s (confidence %.2f)\n"
                  "      lid opening: %zu upper + %zu lower margin vertices, %.2f mm from the globe%s (confidence %.2f)\n"
                  "      attached to the lids (lashes, tear line, occlusion): %zu vertices (%s)\n",
                  side_name(e.eyeball.side), e.eyeball.centre.x(), e.eyeball.centre.y(), e.eyeball.centre.z(),
                  e.eyeball.radius_mm, re.eyeball_vertices, re.sphere_rms_mm, re.posterior_rms_mm,
                  re.front_found ? "iris/cornea found" : "no iris or cornea found", re.globe_confidence,
                  re.upper_margin_vertices, re.lower_margin_vertices, re.margin_clearance_mm,
                  re.lid_opening_closed_skin ? ", closed skin" : "", re.lid_confidence, re.attached_vertices,
                  confidence_text(re.attached_confidence).c_str());
    s << buf;
    // The measured globe, and the skin the head itself puts inside it at rest.
    size_t inside = 0;
    float deepest = 0;
    for (uint32_t v : clearance_vertices(mesh, e)) {
      const float d = eyeball_signed_distance(e.eyeball, e.eyeball.primary_direction, mesh.positions[v]);
      if (d < 0) ++inside, deepest = std::min(deepest, d);
    }
    std::snprintf(buf, sizeof buf,
                  "      globe surface: measured profile, corneal apex %.2f mm, %.2f-%.2f mm from the centre, "
                  "up to %.2f mm off axisymmetric\n"
                  "      skin inside the globe at rest: %zu vertices, deepest %.2f mm (every method keeps it at its "
                  "rest depth; clearance and penetration are measured from there)\n",
                  re.globe_apex_mm, re.globe_min_radius_mm, re.globe_max_radius_mm, re.globe_azimuthal_spread_mm, inside,
                  -deepest);
    s << buf;
    s << muscle_lines(muscles[size_t(i)]);
  }
  for (const RigReport::PartClass& p : r.parts)
    s << "part class " << p.name << ": " << p.vertices << " vertices, by " << (p.by_geometry ? "geometry" : "names")
      << " (" << confidence_text(p.confidence) << ")\n";
  for (const std::string& n : r.notes) s << "note: " << n << "\n";
  for (const std::string& n : notes) s << "note: " << n << "\n";
  return s.str();
}

int run_rig(const RigOptions& o) {
  Result<Mesh> mesh = load_head_mesh(o.head);
  if (!mesh) {
    std::fprintf(stderr, "palpebra rig: error: %s\n", mesh.error().message.c_str());
    return 1;
  }
  RigReport report;
  Result<HeadRig> rig = auto_rig(*mesh, &report);
  if (!rig) {
    std::fprintf(stderr, "palpebra rig: error: %s: %s\n", o.head.head.c_str(), rig.error().message.c_str());
    return 1;
  }
  Head head{std::move(*mesh), std::move(*rig)};
  if (head.mesh.normals.size() != head.mesh.positions.size()) compute_normals(head.mesh);
  std::vector<std::string> notes;
  const std::array<PlacedLidMuscles, 2> muscles = place_muscles(head, notes);
  const std::string text = summary(o.head, head.mesh, head.rig, report, muscles, notes);
  std::fputs(text.c_str(), stdout);
  if (!o.out.empty()) {
    if (Result<void> w = io::write_rig_json(o.out, head.rig, head.mesh); !w) {
      std::fprintf(stderr, "palpebra rig: error: %s\n", w.error().message.c_str());
      return 1;
    }
    std::fprintf(stderr, "palpebra rig: wrote %s\n", o.out.c_str());
  }
  if (o.report) {
    const std::string path = (o.out.empty() ? std::string("head.rig.json") : o.out) + ".report.txt";
    if (Result<void> w = io::write_bytes_atomically(path, text); !w) {
      std::fprintf(stderr, "palpebra rig: error: %s\n", w.error().message.c_str());
      return 1;
    }
    std::fprintf(stderr, "palpebra rig: wrote %s\n", path.c_str());
    const std::string picture = (o.out.empty() ? std::string("head.rig.json") : o.out) + ".report.png";
    if (Result<void> w = write_rig_picture(picture, head, muscles); !w) {
      std::fprintf(stderr, "palpebra rig: error: %s\n", w.error().message.c_str());
      return 1;
    }
    std::fprintf(stderr, "palpebra rig: wrote %s\n", picture.c_str());
  }
  return 0;
}
}  // namespace

void add_rig_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<RigOptions>();
  CLI::App* sub = app.add_subcommand("rig", "Rig a head mesh automatically: eyeballs, lid margins, attached parts");
  sub->add_option("head", o->head.head, "head mesh (.obj, .gltf, .glb), 'default' (the scanned head) or 'builtin'")->required();
  sub->add_option("--units", o->head.units, "units of the head file: mm, cm or m")->check(CLI::IsMember({"mm", "cm", "m"}));
  sub->add_option("--out", o->out, "write the rig as JSON (e.g. head.rig.json)");
  sub->add_flag("--report", o->report, "also write a text summary with a confidence for each part, and a picture of the rig");
  sub->callback([o, &run] { run = [o] { return run_rig(*o); }; });
}

}  // namespace palpebra::cli
