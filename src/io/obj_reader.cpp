// Wavefront OBJ reader: one pass over the text, std::from_chars per number.
//
// Welded like the file: mesh vertex i is `v` number i + 1. Parts come from
// `usemtl` (preferred) or `g` / `o` names. See palpebra/io/obj.hpp.
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "palpebra/io/obj.hpp"
#include "read_file.hpp"

namespace palpebra::io {

namespace {

using detail::quote;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

// Splits a line into whitespace-separated tokens on demand.
struct Tokens {
  std::string_view rest;
  bool next(std::string_view& tok) {
    size_t i = 0;
    while (i < rest.size() && is_space(rest[i])) ++i;
    if (i == rest.size()) {
      rest = {};
      return false;
    }
    size_t j = i;
    while (j < rest.size() && !is_space(rest[j])) ++j;
    tok = rest.substr(i, j - i);
    rest = rest.substr(j);
    return true;
  }
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Heuristic: OBJ is text. NUL bytes or many control bytes near the start mean
// binary data (a .glb, an image, a compressed file renamed .obj).
std::string binary_reason(std::string_view text) {
  if (text.size() >= 4 && text.substr(0, 4) == "glTF") return "it starts with the GLB magic 'glTF'";
  const size_t n = std::min<size_t>(text.size(), 4096);
  size_t control = 0;
  for (size_t i = 0; i < n; ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == 0) return "it contains NUL bytes (binary data)";
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v') ++control;
  }
  if (control * 20 > n) return "it contains binary data";
  return {};
}

class ObjParser {
 public:
  ObjParser(std::string_view text, const std::string& name, double scale, const LoadLimits& limits)
      : text_(text), name_(name), scale_(scale), limits_(limits) {}

  Result<Mesh> run() {
    try {
      if (text_.size() > limits_.max_file_bytes)
        return Error{name_ + ": " + over_limit("the text has " + std::to_string(text_.size()) + " bytes", "file_bytes",
                                               limits_.max_file_bytes)};
      if (std::string why = binary_reason(text_); !why.empty())
        return Error{name_ + ": does not look like an OBJ file: " + why + ", expected text lines such as 'v x y z' and 'f a b c'"};
      size_t pos = 0;
      while (pos < text_.size()) {
        size_t end = text_.find('\n', pos);
        if (end == std::string_view::npos) end = text_.size();
        ++line_;
        parse_line(text_.substr(pos, end - pos));
        pos = end + 1;
      }
      return finish();
    } catch (const Failure& f) {
      return Error{f.what()};
    } catch (const std::bad_alloc&) {
      return Error{name_ + ":" + std::to_string(line_) + ": out of memory, expected a smaller mesh"};
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Failure(name_ + ":" + std::to_string(line_) + ": " + what);
  }

  double number(std::string_view tok, const char* keyword, int want) const {
    std::string_view t = tok;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    double value = 0;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    const std::string expected = std::string(", expected ") + std::to_string(want) + " numbers after '" + keyword + "'";
    if (ec == std::errc::result_out_of_range)
      fail("coordinate " + quote(tok) + " is out of range" + expected + " (finite, within float range)");
    if (ec != std::errc() || p != t.data() + t.size() || t.empty()) fail(quote(tok) + " is not a number" + expected);
    if (!std::isfinite(value)) fail("coordinate " + quote(tok) + " is not finite" + expected + " (finite)");
    if (std::fabs(value * scale_) > std::numeric_limits<float>::max())
      fail("coordinate " + quote(tok) + " is out of range" + expected + " (finite, within float range)");
    return value;
  }

  // Reads `want` numbers (at least `need`), ignoring any extra (w, colours).
  int numbers(Tokens& toks, const char* keyword, int need, int want, double* out) const {
    std::string_view tok;
    int n = 0;
    while (n < want && toks.next(tok)) out[n++] = number(tok, keyword, need);
    if (n < need)
      fail(std::string("too few numbers after '") + keyword + "': got " + std::to_string(n) + ", expected " +
           std::to_string(need));
    return n;
  }

  // Resolves a 1-based or negative OBJ index against `count` elements read so far.
  uint32_t index(std::string_view tok, std::string_view whole, const char* what, size_t count) const {
    long long v = 0;
    auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec == std::errc::result_out_of_range)
      fail(std::string(what) + " index " + quote(tok) + " in " + quote(whole) + " is out of range, expected 1.." +
           std::to_string(count));
    if (ec != std::errc() || p != tok.data() + tok.size() || tok.empty())
      fail(quote(whole) + " is not a face vertex, expected v, v/vt, v//vn or v/vt/vn with integer indices");
    if (v == 0) fail(std::string(what) + " index 0 in " + quote(whole) + ", expected 1-based indices (or negative relative ones)");
    long long resolved = v > 0 ? v - 1 : static_cast<long long>(count) + v;
    if (resolved < 0 || resolved >= static_cast<long long>(count))
      fail(std::string(what) + " index " + std::to_string(v) + " is out of range: the file has " + std::to_string(count) +
           " '" + what + "' lines so far, expected 1.." + std::to_string(count) +
           " or -1..-" + std::to_string(count));
    return static_cast<uint32_t>(resolved);
  }

  void parse_line(std::string_view line) {
    Tokens toks{line};
    std::string_view key;
    if (!toks.next(key)) return;
    if (key[0] == '#') {
      parse_comment(line);
      return;
    }
    if (key == "v") {
      double c[3];
      numbers(toks, "v", 3, 3, c);
      if (positions_.size() >= limits_.max_vertices)
        fail(over_limit(std::to_string(positions_.size() + 1) + " vertices", "vertices", limits_.max_vertices));
      if (positions_.size() >= std::numeric_limits<uint32_t>::max() - 1) fail("too many vertices, expected fewer than 2^32");
      positions_.emplace_back(float(c[0] * scale_), float(c[1] * scale_), float(c[2] * scale_));
    } else if (key == "vt") {
      double c[2] = {0, 0};
      numbers(toks, "vt", 1, 2, c);
      uvs_.emplace_back(float(c[0]), float(c[1]));
    } else if (key == "vn") {
      double c[3];
      numbers(toks, "vn", 3, 3, c);
      normals_.emplace_back(float(c[0]), float(c[1]), float(c[2]));
    } else if (key == "f") {
      parse_face(toks);
    } else if (key == "usemtl") {
      material_ = std::string(trim(toks.rest));
      if (material_.empty()) fail("'usemtl' without a name, expected 'usemtl <material name>'");
      current_part_ = -1;
    } else if (key == "g" || key == "o") {
      group_ = std::string(trim(toks.rest));
      if (material_.empty()) current_part_ = -1;
    }
    // mtllib, s, l, p, cstype... and unknown keywords: ignored.
  }

  void parse_comment(std::string_view line) {
    // "# palpebra-part-kind <kind> <name>": the part kinds palpebra wrote.
    static constexpr std::string_view tag = "palpebra-part-kind";
    std::string_view rest = trim(line.substr(line.find('#') + 1));
    if (rest.substr(0, tag.size()) != tag) return;
    Tokens toks{rest.substr(tag.size())};
    std::string_view kind;
    if (!toks.next(kind)) return;
    std::string part(trim(toks.rest));
    for (int k = 0; k <= static_cast<int>(PartKind::other); ++k)
      if (kind == part_kind_name(static_cast<PartKind>(k))) declared_kinds_[part] = static_cast<PartKind>(k);
  }

  uint16_t part_index() {
    if (current_part_ >= 0) return static_cast<uint16_t>(current_part_);
    std::string name = !material_.empty() ? material_ : !group_.empty() ? group_ : std::string("default");
    auto it = part_of_name_.find(name);
    if (it == part_of_name_.end()) {
      if (mesh_.parts.size() >= std::numeric_limits<uint16_t>::max())
        fail("too many parts, expected at most 65535 distinct usemtl / g names");
      auto declared = declared_kinds_.find(name);
      PartKind kind = declared != declared_kinds_.end() ? declared->second : part_kind_from_name(name);
      it = part_of_name_.emplace(name, mesh_.add_part(name, kind)).first;
    }
    current_part_ = it->second;
    return it->second;
  }

  void parse_face(Tokens& toks) {
    corners_.clear();
    std::string_view tok;
    while (toks.next(tok)) {
      // v, v/vt, v//vn, v/vt/vn
      std::string_view parts[3];
      int n = 0;
      size_t start = 0;
      for (;;) {
        size_t slash = tok.find('/', start);
        if (n == 3) fail(quote(tok) + " has too many '/', expected v, v/vt, v//vn or v/vt/vn");
        parts[n++] = tok.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
        if (slash == std::string_view::npos) break;
        start = slash + 1;
      }
      Corner c;
      c.v = index(parts[0], tok, "v", positions_.size());
      if (n >= 2 && !parts[1].empty()) c.vt = static_cast<int64_t>(index(parts[1], tok, "vt", uvs_.size()));
      else if (n == 2) fail(quote(tok) + " ends after '/', expected a vt index (v/vt) or v//vn");
      if (n == 3) {
        if (parts[2].empty()) fail(quote(tok) + " ends after '/', expected a vn index (v/vt/vn or v//vn)");
        c.vn = static_cast<int64_t>(index(parts[2], tok, "vn", normals_.size()));
      }
      corners_.push_back(c);
    }
    if (corners_.size() < 3)
      fail("face with " + std::to_string(corners_.size()) + " vertices, expected at least 3");
    const uint16_t part = part_index();
    for (const Corner& c : corners_) {
      if (c.vt >= 0) {
        if (vertex_uv_.size() <= c.v) vertex_uv_.resize(positions_.size(), -1);
        if (vertex_uv_[c.v] < 0) vertex_uv_[c.v] = c.vt;
      }
      if (c.vn >= 0) {
        if (vertex_normal_.size() <= c.v) vertex_normal_.resize(positions_.size(), -1);
        if (vertex_normal_[c.v] < 0) vertex_normal_[c.v] = c.vn;
      }
    }
    if (mesh_.triangles.size() + (corners_.size() - 2) > limits_.max_triangles)
      fail(over_limit(std::to_string(mesh_.triangles.size() + corners_.size() - 2) + " triangles", "triangles",
                      limits_.max_triangles));
    for (size_t i = 1; i + 1 < corners_.size(); ++i) {
      mesh_.triangles.push_back({corners_[0].v, corners_[i].v, corners_[i + 1].v});
      mesh_.triangle_part.push_back(part);
      for (size_t c : {size_t(0), i, i + 1}) corner_vt_.push_back(corners_[c].vt);
    }
  }

  Result<Mesh> finish() {
    if (mesh_.triangles.empty()) {
      if (positions_.empty())
        return Error{name_ + ": does not look like an OBJ file: no 'v' or 'f' lines, expected text lines such as 'v x y z' and 'f a b c'"};
      return Error{name_ + ": no faces, expected at least one 'f' line"};
    }
    mesh_.positions = std::move(positions_);
    const size_t nv = mesh_.positions.size();
    if (!vertex_uv_.empty()) {
      vertex_uv_.resize(nv, -1);
      mesh_.uvs.assign(nv, Vec2::Zero());
      for (size_t v = 0; v < nv; ++v)
        if (vertex_uv_[v] >= 0) mesh_.uvs[v] = uvs_[static_cast<size_t>(vertex_uv_[v])];
      // A UV seam: some corner's uv differs from its vertex's first. Then every
      // corner keeps its own (a corner without vt takes its vertex's uv).
      bool seam = false;
      for (size_t i = 0; i < corner_vt_.size() && !seam; ++i)
        if (corner_vt_[i] >= 0 && uvs_[size_t(corner_vt_[i])] != mesh_.uvs[mesh_.triangles[i / 3][i % 3]]) seam = true;
      if (seam) {
        mesh_.corner_uvs.resize(corner_vt_.size());
        for (size_t i = 0; i < corner_vt_.size(); ++i)
          mesh_.corner_uvs[i] = corner_vt_[i] >= 0 ? uvs_[size_t(corner_vt_[i])] : mesh_.uvs[mesh_.triangles[i / 3][i % 3]];
      }
    }
    // File normals when every used vertex has one; otherwise recompute them all.
    bool all_normals = !vertex_normal_.empty();
    if (all_normals) {
      vertex_normal_.resize(nv, -1);
      for (const Triangle& t : mesh_.triangles)
        for (uint32_t v : t)
          if (vertex_normal_[v] < 0) all_normals = false;
    }
    if (all_normals) {
      mesh_.normals.assign(nv, Vec3::UnitZ());
      for (size_t v = 0; v < nv; ++v)
        if (vertex_normal_[v] >= 0) {
          // In double: a file normal near the float range would overflow its length.
          const Eigen::Vector3d n = normals_[static_cast<size_t>(vertex_normal_[v])].cast<double>();
          const double len = n.norm();
          mesh_.normals[v] = len > 0 ? Vec3((n / len).cast<float>()) : Vec3(Vec3::UnitZ());
        }
    } else {
      compute_normals(mesh_);
    }
    return std::move(mesh_);
  }

  struct Corner {
    uint32_t v = 0;
    int64_t vt = -1, vn = -1;
  };

  std::string_view text_;
  const std::string& name_;
  double scale_;
  LoadLimits limits_;
  size_t line_ = 0;
  Mesh mesh_;
  std::vector<Vec3> positions_, normals_;
  std::vector<Vec2> uvs_;
  std::vector<int64_t> vertex_uv_, vertex_normal_;
  std::vector<int64_t> corner_vt_;  // per triangle corner: its vt index, or -1
  std::vector<Corner> corners_;
  std::string material_, group_;
  int current_part_ = -1;
  std::unordered_map<std::string, uint16_t> part_of_name_;
  std::unordered_map<std::string, PartKind> declared_kinds_;
};

}  // namespace

Result<Mesh> parse_obj(std::string_view text, const std::string& name, const MeshLoadOptions& options) {
  return ObjParser(text, name, millimetres_per(options.units.value_or(Units::mm)), options.limits).run();
}

Result<Mesh> read_obj(std::istream& in, const std::string& name, const MeshLoadOptions& options) {
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > options.limits.max_file_bytes)
      return Error{name + ": " + over_limit("the stream has more than " + std::to_string(options.limits.max_file_bytes) + " bytes",
                                            "file_bytes", options.limits.max_file_bytes)};
  }
  if (in.bad()) return Error{name + ": read error, expected a readable stream"};
  return parse_obj(text, name, options);
}

Result<Mesh> load_obj(const std::filesystem::path& path, const MeshLoadOptions& options) {
  auto bytes = detail::read_file_bytes(path, options.limits.max_file_bytes);
  if (!bytes) return bytes.error();
  return parse_obj(*bytes, path.string(), options);
}

}  // namespace palpebra::io
