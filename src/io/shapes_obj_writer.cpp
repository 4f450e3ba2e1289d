// The eye shape set as a folder of OBJ files (palpebra/io/shapes_obj.hpp).
#include <unistd.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include "palpebra/io/atomic_file.hpp"
#include "palpebra/io/obj.hpp"
#include "palpebra/io/shapes_obj.hpp"
#include "read_file.hpp"

namespace palpebra::io {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

void put(std::string& s, float x) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, p);
}

}  // namespace

Result<std::string> replace_obj_positions(std::string_view text, const std::string& name,
                                          std::span<const Vec3> positions_mm, Units units) {
  const double scale = 1.0 / millimetres_per(units);
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  size_t pos = 0, k = 0, line = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    const bool has_newline = end != std::string_view::npos;
    if (!has_newline) end = text.size();
    const std::string_view l = text.substr(pos, end - pos);
    ++line;
    size_t i = 0;
    while (i < l.size() && is_space(l[i])) ++i;
    if (i + 1 < l.size() && l[i] == 'v' && is_space(l[i + 1])) {
      if (k >= positions_mm.size())
        return Error{name + ":" + std::to_string(line) + ": more 'v' lines than the head's " +
                     std::to_string(positions_mm.size()) + " vertices, expected the file the head was loaded from"};
      // Skip 'v' and three coordinates; keep the rest of the line.
      size_t j = i + 1;
      for (int c = 0; c < 3; ++c) {
        while (j < l.size() && is_space(l[j])) ++j;
        while (j < l.size() && !is_space(l[j])) ++j;
      }
      out.append(l.substr(0, i));
      out += "v ";
      const Vec3& p = positions_mm[k++];
      for (int c = 0; c < 3; ++c) {
        if (c) out += ' ';
        put(out, units == Units::mm ? p[c] : float(double(p[c]) * scale));
      }
      out.append(l.substr(j));
    } else {
      out.append(l);
    }
    if (has_newline) out += '\n';
    pos = end + 1;
  }
  if (k != positions_mm.size())
    return Error{name + ": " + std::to_string(k) + " 'v' lines, but the head has " + std::to_string(positions_mm.size()) +
                 " vertices, expected the file the head was loaded from"};
  return out;
}

Result<void> write_shapes_obj_folder(const std::filesystem::path& folder, const Head& head, const EyeShapeSet& set,
                                     const ShapesObjSource& source) {
  const Mesh& rest = head.mesh;
  std::optional<std::string> text;
  if (source.obj_file) {
    Result<std::string> bytes = detail::read_file_bytes(*source.obj_file);
    if (!bytes) return bytes.error();
    text = std::move(*bytes);
  }
  // Every file's text first: nothing is written unless all can be.
  std::vector<std::pair<std::string, std::string>> files;
  const auto make = [&](const std::string& file, const Mesh& mesh) -> Result<void> {
    if (text) {
      Result<std::string> t = replace_obj_positions(*text, source.obj_file->string(), mesh.positions, source.units);
      if (!t) return t.error();
      files.emplace_back(file, std::move(*t));
    } else {
      std::ostringstream s;
      if (Result<void> w = write_obj(mesh, s, source.units); !w) return Error{file + ": " + w.error().message};
      files.emplace_back(file, s.str());
    }
    return {};
  };
  if (Result<void> r = make("neutral.obj", rest); !r) return r;
  Mesh shaped = rest;
  for (const EyeShape& s : set.shapes) {
    for (size_t i = 0; i < s.vertices.size(); ++i) shaped.positions[s.vertices[i]] = rest.positions[s.vertices[i]] + s.deltas[i];
    if (Result<void> r = make(s.definition.name + ".obj", shaped); !r) return r;
    for (uint32_t v : s.vertices) shaped.positions[v] = rest.positions[v];
  }

  std::error_code ec;
  if (std::filesystem::exists(folder, ec)) {
    if (!std::filesystem::is_directory(folder, ec))
      return Error{folder.string() + ": exists and is not a folder, expected a folder (or no file) for the OBJ shapes"};
    for (const auto& [file, bytes] : files)
      if (Result<void> w = write_bytes_atomically(folder / file, bytes); !w) return w;
    return {};
  }
  const std::filesystem::path parent = folder.has_parent_path() ? folder.parent_path() : std::filesystem::path(".");
  // (Appended piecewise: GCC 12 warns a false -Wrestrict on "." + s + "...", its PR 105651.)
  std::string tmp_name = ".";
  tmp_name += folder.filename().string();
  tmp_name += ".tmp-";
  tmp_name += std::to_string(::getpid());
  const std::filesystem::path tmp = parent / tmp_name;
  std::filesystem::remove_all(tmp, ec);
  if (!std::filesystem::create_directories(tmp, ec) || ec)
    return Error{folder.string() + ": cannot create the folder: " + ec.message()};
  for (const auto& [file, bytes] : files) {
    std::ofstream out(tmp / file, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (!out) {
      std::filesystem::remove_all(tmp, ec);
      return Error{(folder / file).string() + ": cannot write, expected a writable folder"};
    }
  }
  std::filesystem::rename(tmp, folder, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove_all(tmp, ec);
    return Error{folder.string() + ": cannot create the folder: " + why};
  }
  return {};
}

}  // namespace palpebra::io
