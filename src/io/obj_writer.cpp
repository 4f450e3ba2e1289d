// Wavefront OBJ writer: shortest exact float text, one usemtl run per part.
#include <charconv>
#include <map>
#include <string>

#include "palpebra/io/atomic_file.hpp"
#include "palpebra/io/obj.hpp"

namespace palpebra::io {

namespace {

void put(std::string& s, float x) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, x);  // shortest text that reads back as x
  s.append(buf, p);
}

void put(std::string& s, uint64_t x) {
  char buf[24];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, p);
}

// Part names go on one line: line breaks would start a new statement.
std::string one_line(const std::string& name) {
  std::string out = name.empty() ? std::string("unnamed") : name;
  for (char& c : out)
    if (c == '\n' || c == '\r' || c == '\0') c = '_';
  return out;
}

}  // namespace

Result<void> write_obj(const Mesh& mesh, std::ostream& out, Units units) {
  if (const Result<void> ok = validate_mesh(mesh); !ok)
    return Error{"cannot write OBJ: invalid mesh: " + ok.error().message + ", expected a valid mesh"};
  const float scale = static_cast<float>(1.0 / millimetres_per(units));
  const bool uv = !mesh.uvs.empty(), nrm = !mesh.normals.empty();
  std::string s;
  s.reserve(mesh.vertex_count() * 80 + mesh.triangle_count() * 40);
  s += "# written by palpebra; units: ";
  s += units == Units::mm ? "mm" : units == Units::cm ? "cm" : "m";
  s += "\n# ";
  put(s, uint64_t(mesh.vertex_count()));
  s += " vertices, ";
  put(s, uint64_t(mesh.triangle_count()));
  s += " triangles\n";
  for (const Part& p : mesh.parts) {
    s += "# palpebra-part-kind ";
    s += part_kind_name(p.kind);
    s += ' ';
    s += one_line(p.name);
    s += '\n';
  }
  for (const Vec3& p : mesh.positions) {
    s += "v ";
    put(s, scale == 1.0f ? p.x() : p.x() * scale);
    s += ' ';
    put(s, scale == 1.0f ? p.y() : p.y() * scale);
    s += ' ';
    put(s, scale == 1.0f ? p.z() : p.z() * scale);
    s += '\n';
  }
  // With a UV seam, one vt per distinct corner uv (in order of first use).
  std::vector<uint32_t> corner_vt;
  std::vector<Vec2> vts;
  if (uv && !mesh.corner_uvs.empty()) {
    std::map<std::pair<float, float>, uint32_t> index;
    corner_vt.reserve(mesh.corner_uvs.size());
    for (const Vec2& t : mesh.corner_uvs) {
      auto [it, added] = index.emplace(std::pair{t.x(), t.y()}, uint32_t(vts.size()));
      if (added) vts.push_back(t);
      corner_vt.push_back(it->second);
    }
  }
  if (uv)
    for (const Vec2& t : corner_vt.empty() ? mesh.uvs : vts) {
      s += "vt ";
      put(s, t.x());
      s += ' ';
      put(s, t.y());
      s += '\n';
    }
  if (nrm)
    for (const Vec3& n : mesh.normals) {
      s += "vn ";
      put(s, n.x());
      s += ' ';
      put(s, n.y());
      s += ' ';
      put(s, n.z());
      s += '\n';
    }
  int current = -1;
  for (size_t f = 0; f < mesh.triangle_count(); ++f) {
    const int part = mesh.part_of(f);
    if (part != current) {
      const std::string name = part < static_cast<int>(mesh.parts.size()) ? one_line(mesh.parts[part].name) : "default";
      s += "g " + name + "\nusemtl " + name + "\n";
      current = part;
    }
    s += 'f';
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = mesh.triangles[f][size_t(c)];
      s += ' ';
      put(s, uint64_t(v) + 1);
      if (uv || nrm) {
        s += '/';
        if (uv) put(s, uint64_t(corner_vt.empty() ? v : corner_vt[3 * f + size_t(c)]) + 1);
        if (nrm) {
          s += '/';
          put(s, uint64_t(v) + 1);
        }
      }
    }
    s += '\n';
  }
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
  if (!out) return Error{"cannot write OBJ: the output stream failed, expected a writable stream"};
  return {};
}

Result<void> save_obj(const Mesh& mesh, const std::filesystem::path& path, Units units) {
  auto r = write_file_atomically(path, [&](std::ostream& out) { return write_obj(mesh, out, units); });
  if (!r && r.error().message.rfind("cannot write OBJ", 0) == 0) return Error{path.string() + ": " + r.error().message};
  return r;
}

}  // namespace palpebra::io
