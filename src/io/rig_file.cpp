// Rig JSON reading and writing.
#include "palpebra/io/rig_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "nesting_depth.hpp"
#include "palpebra/io/atomic_file.hpp"
#include "read_file.hpp"

namespace palpebra::io {

using nlohmann::json;

namespace {
json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

struct Reader {
  std::string file;
  const Mesh& mesh;
  std::string at(const std::string& field) const { return file + ": " + field + ": "; }
  Vec3 vec3(const json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 3) throw Failure(at(field) + "expected an array of 3 numbers");
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
      if (!j[size_t(i)].is_number()) throw Failure(at(field) + "expected numbers");
      v[i] = j[size_t(i)].get<float>();
      if (!std::isfinite(v[i])) throw Failure(at(field) + "expected finite numbers");
    }
    return v;
  }
  float number(const json& j, const std::string& field, float lo, float hi) const {
    if (!j.is_number()) throw Failure(at(field) + "expected a number");
    const float v = j.get<float>();
    if (!(v >= lo && v <= hi)) {
      // A rig written in other units than millimetres (a common mix-up).
      std::string hint;
      if (v > 0 && v * 1000 >= lo && v * 1000 <= hi) hint = " (this looks like metres; rig files are in millimetres)";
      else if (v > 0 && v * 10 >= lo && v * 10 <= hi) hint = " (this looks like centimetres; rig files are in millimetres)";
      char range[96];
      std::snprintf(range, sizeof range, "expected a number in [%g, %g] mm, got %g", double(lo), double(hi), double(v));
      throw Failure(at(field) + range + hint);
    }
    return v;
  }
  // The eyeball vertices must lie about radius_mm from centre_mm: otherwise the
  // rig and the mesh are in different units (or the rig is for another mesh).
  void check_eyeball_fits_mesh(const Eyeball& e, const std::string& field) const {
    if (e.vertices.empty()) return;
    std::vector<float> d;
    d.reserve(e.vertices.size());
    for (uint32_t v : e.vertices) d.push_back((mesh.positions[v] - e.centre).norm());
    std::nth_element(d.begin(), d.begin() + ptrdiff_t(d.size() / 2), d.end());
    const float median = d[d.size() / 2];
    if (!(median >= 0.5f * e.radius_mm && median <= 1.5f * e.radius_mm))
      throw Failure(at(field + ".eyeball_vertices") + "the eyeball vertices lie " + std::to_string(median) +
                    " mm from centre_mm (median), expected about radius_mm = " + std::to_string(e.radius_mm) +
                    ": are the mesh and the rig in the same units (mm; see --units) and is the rig for this mesh?");
  }
  std::vector<uint32_t> indices(const json& j, const std::string& field, bool required = true) const {
    if (j.is_null() && !required) return {};
    if (!j.is_array()) throw Failure(at(field) + "expected an array of vertex indices");
    std::vector<uint32_t> out;
    for (size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_number_integer() || j[i].get<long long>() < 0 || j[i].get<long long>() >= (long long)mesh.positions.size())
        throw Failure(at(field + "[" + std::to_string(i) + "]") + "expected a vertex index in [0, " +
                      std::to_string(mesh.positions.size()) + ")");
      out.push_back(j[i].get<uint32_t>());
    }
    return out;
  }
};
}  // namespace

Result<void> write_rig_json(const std::filesystem::path& path, const HeadRig& rig, const Mesh& mesh) {
  json j;
  j["format"] = "palpebra-rig";
  j["version"] = 1;
  j["mesh"] = {{"vertices", mesh.positions.size()}, {"triangles", mesh.triangles.size()}};
  for (const EyeRig& e : rig.eyes) {
    json je;
    je["centre_mm"] = vec(e.eyeball.centre);
    je["radius_mm"] = e.eyeball.radius_mm;
    je["cornea_radius_mm"] = e.eyeball.cornea_radius_mm;
    je["cornea_diameter_mm"] = e.eyeball.cornea_diameter_mm;
    je["primary_direction"] = vec(e.eyeball.primary_direction);
    je["up"] = vec(e.eyeball.up);
    je["optical_axis"] = vec(e.eyeball.optical_axis);
    if (e.eyeball.profile) je["globe_profile_mm"] = e.eyeball.profile->radius_mm;
    je["eyeball_vertices"] = e.eyeball.vertices;
    je["upper_margin"] = e.upper_margin;
    je["lower_margin"] = e.lower_margin;
    if (!e.upper_crease.empty()) je["upper_crease"] = e.upper_crease;
    if (e.has_visible_margin()) {
      je["visible_upper"] = e.visible_upper;
      je["visible_lower"] = e.visible_lower;
    }
    je["attached"] = json::array();
    for (auto [v, m] : e.attached) je["attached"].push_back({v, m});
    if (!e.canthal.empty()) je["canthal"] = e.canthal;
    j["eyes"][side_name(e.eyeball.side)] = je;
  }
  return write_bytes_atomically(path, j.dump(1) + "\n");
}

Result<HeadRig> read_rig_json(const std::filesystem::path& path, const Mesh& mesh, const LoadLimits& limits) {
  Result<std::string> text = detail::read_file_bytes(path, limits.max_file_bytes);
  if (!text) return text.error();
  return parse_rig_json(*text, path.string(), mesh, limits);
}

Result<HeadRig> parse_rig_json(std::string_view text, const std::string& name, const Mesh& mesh, const LoadLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    return Error{name + ": " + over_limit("the text has " + std::to_string(text.size()) + " bytes", "file_bytes",
                                          limits.max_file_bytes)};
  if (auto r = detail::check_nesting_depth(text, name, limits.max_nesting_depth); !r) return r.error();
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) return Error{name + ": not valid JSON (expected a rig from `palpebra rig --out`)"};
  try {
    Reader r{name, mesh};
    if (!j.is_object() || j.value("format", "") != "palpebra-rig") throw Failure(r.at("format") + "expected \"palpebra-rig\"");
    // Compared as JSON values: a float such as 5e94 must not be cast to an integer.
    if (!(j.value("version", json()) == 1)) throw Failure(r.at("version") + "expected 1");
    if (j.contains("mesh")) {
      const json declared = j["mesh"].is_object() ? j["mesh"].value("vertices", json()) : json();
      if (!declared.is_number_unsigned() && !(declared.is_number_integer() && declared.get<long long>() >= 0))
        throw Failure(r.at("mesh.vertices") + "expected the vertex count of the mesh the rig was made for");
      if (declared.get<unsigned long long>() != mesh.positions.size())
        throw Failure(r.at("mesh.vertices") + "the rig was made for a mesh of " + declared.dump() +
                      " vertices, this one has " + std::to_string(mesh.positions.size()));
      // The triangle count is informative (a re-triangulated mesh keeps its rig), but must be a count.
      const json triangles = j["mesh"].value("triangles", json());
      if (!triangles.is_null() && !triangles.is_number_unsigned() &&
          !(triangles.is_number_integer() && triangles.get<long long>() >= 0))
        throw Failure(r.at("mesh.triangles") + "expected the triangle count of the mesh the rig was made for");
    }
    HeadRig rig;
    for (Side s : {Side::left, Side::right}) {
      const std::string base = std::string("eyes.") + side_name(s);
      if (!j.contains("eyes") || !j["eyes"].contains(side_name(s))) throw Failure(r.at(base) + "missing");
      const json& je = j["eyes"][side_name(s)];
      EyeRig& e = rig[s];
      e.eyeball.side = s;
      e.eyeball.centre = r.vec3(je.value("centre_mm", json()), base + ".centre_mm");
      e.eyeball.radius_mm = r.number(je.value("radius_mm", json()), base + ".radius_mm", 1, 100);
      e.eyeball.cornea_radius_mm = r.number(je.value("cornea_radius_mm", json(7.8)), base + ".cornea_radius_mm", 1, 100);
      e.eyeball.cornea_diameter_mm = r.number(je.value("cornea_diameter_mm", json(11.5)), base + ".cornea_diameter_mm", 1, 100);
      e.eyeball.primary_direction = r.vec3(je.value("primary_direction", json()), base + ".primary_direction").normalized();
      e.eyeball.up = r.vec3(je.value("up", json::array({0, 1, 0})), base + ".up").normalized();
      e.eyeball.optical_axis =
          je.contains("optical_axis") ? r.vec3(je["optical_axis"], base + ".optical_axis").normalized() : e.eyeball.primary_direction;
      if (je.contains("globe_profile_mm")) {
        const json& jp = je["globe_profile_mm"];
        const std::string field = base + ".globe_profile_mm";
        constexpr size_t n = GlobeProfile::kSamples;
        if (!jp.is_array() || jp.size() != n)
          throw Failure(r.at(field) + "expected an array of " + std::to_string(n) +
                        " radii (mm), from the corneal apex to the posterior pole");
        GlobeProfile profile;
        for (size_t i = 0; i < n; ++i)
          profile.radius_mm[i] = r.number(jp[i], field + "[" + std::to_string(i) + "]", 1, 100);
        e.eyeball.profile = profile;
      }
      e.eyeball.vertices = r.indices(je.value("eyeball_vertices", json()), base + ".eyeball_vertices");
      r.check_eyeball_fits_mesh(e.eyeball, base);
      e.upper_margin = r.indices(je.value("upper_margin", json()), base + ".upper_margin");
      e.lower_margin = r.indices(je.value("lower_margin", json()), base + ".lower_margin");
      e.upper_crease = r.indices(je.value("upper_crease", json()), base + ".upper_crease", false);
      if (e.upper_margin.size() < 3 || e.lower_margin.size() < 3)
        throw Failure(r.at(base + ".upper_margin") + "expected at least 3 vertices on each margin");
      if (e.upper_margin.front() != e.lower_margin.front() || e.upper_margin.back() != e.lower_margin.back())
        throw Failure(r.at(base + ".lower_margin") + "the margins must start at the same medial canthus and end at the same lateral canthus");
      e.visible_upper = r.indices(je.value("visible_upper", json()), base + ".visible_upper", false);
      e.visible_lower = r.indices(je.value("visible_lower", json()), base + ".visible_lower", false);
      if (!e.visible_upper.empty() || !e.visible_lower.empty()) {
        if (e.visible_upper.size() < 3 || e.visible_lower.size() < 3)
          throw Failure(r.at(base + ".visible_upper") + "expected at least 3 vertices on each visible edge row (or neither row)");
        if (e.visible_upper.front() != e.visible_lower.front() || e.visible_upper.back() != e.visible_lower.back())
          throw Failure(r.at(base + ".visible_lower") +
                        "the visible edge rows must start at the same medial canthus and end at the same lateral canthus");
      }
      const json& att = je.value("attached", json::array());
      if (!att.is_array()) throw Failure(r.at(base + ".attached") + "expected an array of [vertex, margin_vertex] pairs");
      for (size_t i = 0; i < att.size(); ++i) {
        auto pair = r.indices(att[i], base + ".attached[" + std::to_string(i) + "]");
        if (pair.size() != 2) throw Failure(r.at(base + ".attached[" + std::to_string(i) + "]") + "expected [vertex, margin_vertex]");
        e.attached.push_back({pair[0], pair[1]});
      }
      e.canthal = r.indices(je.value("canthal", json()), base + ".canthal", false);
      std::sort(e.canthal.begin(), e.canthal.end());
    }
    return rig;
  } catch (const Failure& f) {
    return Error{f.what()};
  } catch (const json::exception& e) {
    return Error{name + ": " + e.what()};
  }
}

}  // namespace palpebra::io
