// Mesh bookkeeping, part kinds and vertex normals.
#include "palpebra/geometry/mesh.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace palpebra {

const char* part_kind_name(PartKind k) {
  switch (k) {
    case PartKind::skin: return "skin";
    case PartKind::sclera: return "sclera";
    case PartKind::iris: return "iris";
    case PartKind::pupil: return "pupil";
    case PartKind::cornea: return "cornea";
    case PartKind::lid_margin: return "lid_margin";
    case PartKind::lashes: return "lashes";
    case PartKind::teeth: return "teeth";
    case PartKind::canthal: return "canthal";
    case PartKind::other: return "other";
  }
  return "other";
}

PartKind part_kind_from_name(const std::string& name) {
  std::string n;
  for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto has = [&](const char* s) { return n.find(s) != std::string::npos; };
  if (has("lash")) return PartKind::lashes;
  if (has("sclera")) return PartKind::sclera;
  if (has("pupil")) return PartKind::pupil;
  if (has("iris")) return PartKind::iris;
  if (has("cornea")) return PartKind::cornea;
  if (has("margin")) return PartKind::lid_margin;
  if (has("teeth") || has("tooth") || has("gum")) return PartKind::teeth;
  if (has("lacrimal") || has("tear") || has("caruncle") || has("occlusion") ||
      ((has("blend") || has("socket")) && (has("eye") || has("orbit"))))
    return PartKind::canthal;
  if (has("skin") || has("face") || has("head")) return PartKind::skin;
  return PartKind::other;
}

int Mesh::find_part(const std::string& name) const {
  for (size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == name) return static_cast<int>(i);
  return -1;
}

uint16_t Mesh::add_part(std::string name, PartKind kind) {
  parts.push_back(Part{std::move(name), kind});
  return static_cast<uint16_t>(parts.size() - 1);
}

static std::vector<uint32_t> collect_vertices(const Mesh& m, auto&& keep_triangle) {
  std::vector<char> used(m.positions.size(), 0);
  for (size_t f = 0; f < m.triangles.size(); ++f)
    if (keep_triangle(f))
      for (uint32_t v : m.triangles[f]) used[v] = 1;
  std::vector<uint32_t> out;
  for (uint32_t v = 0; v < used.size(); ++v)
    if (used[v]) out.push_back(v);
  return out;
}

std::vector<uint32_t> Mesh::vertices_of_kind(PartKind kind) const {
  return collect_vertices(*this, [&](size_t f) {
    uint16_t p = part_of(f);
    return p < parts.size() && parts[p].kind == kind;
  });
}

std::vector<uint32_t> Mesh::vertices_of_part(uint16_t part) const {
  return collect_vertices(*this, [&](size_t f) { return part_of(f) == part; });
}

Vec2 corner_uv(const Mesh& mesh, size_t f, int c) {
  if (!mesh.corner_uvs.empty()) return mesh.corner_uvs[3 * f + size_t(c)];
  if (mesh.uvs.empty()) return Vec2::Zero();
  return mesh.uvs[mesh.triangles[f][size_t(c)]];
}

uint32_t append_mesh(Mesh& mesh, const Mesh& other) {
  const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
  // Per-corner uvs for both when either has them (before the triangles grow).
  if (!mesh.corner_uvs.empty() || !other.corner_uvs.empty()) {
    if (mesh.corner_uvs.empty())
      for (size_t f = 0; f < mesh.triangles.size(); ++f)
        for (int c = 0; c < 3; ++c) mesh.corner_uvs.push_back(corner_uv(mesh, f, c));
    for (size_t f = 0; f < other.triangles.size(); ++f)
      for (int c = 0; c < 3; ++c) mesh.corner_uvs.push_back(corner_uv(other, f, c));
  }
  const bool had_normals = !mesh.normals.empty() || base == 0;
  const bool had_uvs = !mesh.uvs.empty() || base == 0;
  // Keep optional per-vertex arrays aligned with positions.
  if (!other.normals.empty() && !had_normals) mesh.normals.assign(base, Vec3::UnitZ());
  if (!other.uvs.empty() && !had_uvs) mesh.uvs.assign(base, Vec2::Zero());
  mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
  if (!mesh.normals.empty() || !other.normals.empty()) {
    if (other.normals.empty()) mesh.normals.resize(mesh.positions.size(), Vec3::UnitZ());
    else mesh.normals.insert(mesh.normals.end(), other.normals.begin(), other.normals.end());
  }
  if (!mesh.uvs.empty() || !other.uvs.empty()) {
    if (other.uvs.empty()) mesh.uvs.resize(mesh.positions.size(), Vec2::Zero());
    else mesh.uvs.insert(mesh.uvs.end(), other.uvs.begin(), other.uvs.end());
  }
  if (mesh.parts.empty()) mesh.parts.push_back(Part{"default", PartKind::other});
  if (mesh.triangle_part.empty()) mesh.triangle_part.assign(mesh.triangles.size(), 0);
  std::vector<uint16_t> remap(std::max<size_t>(other.parts.size(), 1), 0);
  for (size_t i = 0; i < other.parts.size(); ++i) {
    int found = mesh.find_part(other.parts[i].name);
    remap[i] = found >= 0 ? static_cast<uint16_t>(found) : mesh.add_part(other.parts[i].name, other.parts[i].kind);
  }
  for (size_t f = 0; f < other.triangles.size(); ++f) {
    const Triangle& t = other.triangles[f];
    mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    mesh.triangle_part.push_back(remap[other.part_of(f)]);
  }
  return base;
}

static Vec3 face_normal_area(const Mesh& m, const Triangle& t) {
  const Vec3& a = m.positions[t[0]];
  return (m.positions[t[1]] - a).cross(m.positions[t[2]] - a);  // |n| = 2·area
}

// The same sums in double: for meshes whose float cross products overflow or
// underflow (coordinates near the ends of the float range, which loaders
// accept), so that every normal stays finite and of unit length.
static void compute_normals_in_double(Mesh& mesh) {
  std::vector<Eigen::Vector3d> sum(mesh.positions.size(), Eigen::Vector3d::Zero());
  for (const Triangle& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.positions[t[0]].cast<double>();
    const Eigen::Vector3d n = (mesh.positions[t[1]].cast<double>() - a).cross(mesh.positions[t[2]].cast<double>() - a);
    for (uint32_t v : t) sum[v] += n;
  }
  for (size_t v = 0; v < sum.size(); ++v) {
    const double len = sum[v].norm();
    mesh.normals[v] = std::isfinite(len) && len > 0 ? Vec3((sum[v] / len).cast<float>()) : Vec3(Vec3::UnitZ());
  }
}

void compute_normals(Mesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), Vec3::Zero());
  for (const Triangle& t : mesh.triangles) {
    Vec3 n = face_normal_area(mesh, t);
    for (uint32_t v : t) mesh.normals[v] += n;
  }
  bool out_of_float_range = false;
  for (Vec3& n : mesh.normals) {
    float len = n.norm();
    out_of_float_range |= !(len >= 1e-15f) || !std::isfinite(len);  // zero too: it may have underflowed
    n = len > 0 ? Vec3(n / len) : Vec3(Vec3::UnitZ());
  }
  if (out_of_float_range) compute_normals_in_double(mesh);
}

NormalUpdate make_normal_update(const Mesh& mesh, std::span<const uint32_t> moving) {
  std::vector<char> moves(mesh.positions.size(), 0), refresh(mesh.positions.size(), 0);
  for (uint32_t v : moving) moves[v] = 1;
  NormalUpdate u;
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (moves[t[0]] || moves[t[1]] || moves[t[2]])
      for (uint32_t v : t) refresh[v] = 1;
  }
  for (uint32_t v = 0; v < refresh.size(); ++v)
    if (refresh[v]) u.vertices.push_back(v);
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    uint8_t mask = static_cast<uint8_t>((refresh[t[0]] ? 1 : 0) | (refresh[t[1]] ? 2 : 0) | (refresh[t[2]] ? 4 : 0));
    if (mask) {
      u.triangles.push_back(f);
      u.corner_mask.push_back(mask);
    }
  }
  // Blocks, filled greedily in the order of `vertices`: a refreshed vertex
  // joins the current block with all its triangles while the block's local
  // vertices stay within kMaxBlockVertices. Each block's triangles keep the
  // order of `triangles`, so every normal is summed in the same order as
  // without blocks.
  constexpr uint32_t none = std::numeric_limits<uint32_t>::max();
  std::vector<std::vector<uint32_t>> incident(u.vertices.size());  // entries of `triangles`
  {
    std::vector<uint32_t> entry(mesh.positions.size(), none);
    for (uint32_t i = 0; i < u.vertices.size(); ++i) entry[u.vertices[i]] = i;
    for (uint32_t i = 0; i < u.triangles.size(); ++i) {
      const Triangle& t = mesh.triangles[u.triangles[i]];
      for (int c = 0; c < 3; ++c)
        if (u.corner_mask[i] & (1 << c)) incident[entry[t[c]]].push_back(i);
    }
  }
  std::vector<uint32_t> local_of(mesh.positions.size(), none), tri_block(u.triangles.size(), none);
  std::vector<uint32_t> block_tris, fresh;
  NormalUpdate::Block blk;
  auto close_block = [&] {
    if (blk.output_count == 0) return;
    std::sort(block_tris.begin(), block_tris.end());
    blk.first_triangle = uint32_t(u.block_triangles.size());
    blk.triangle_count = uint32_t(block_tris.size());
    for (uint32_t i : block_tris) {
      const Triangle& t = mesh.triangles[u.triangles[i]];
      u.block_triangles.push_back({uint16_t(local_of[t[0]]), uint16_t(local_of[t[1]]), uint16_t(local_of[t[2]])});
    }
    for (uint32_t j = blk.first_vertex; j < blk.first_vertex + blk.vertex_count; ++j) local_of[u.block_vertices[j]] = none;
    u.blocks.push_back(blk);
    blk = {};
    blk.first_vertex = uint32_t(u.block_vertices.size());
    blk.first_output = uint32_t(u.block_outputs.size());
    block_tris.clear();
  };
  for (uint32_t k = 0; k < u.vertices.size(); ++k) {
    // The local vertices this one would add.
    fresh.clear();
    for (uint32_t i : incident[k])
      for (uint32_t v : mesh.triangles[u.triangles[i]])
        if (local_of[v] == none && std::find(fresh.begin(), fresh.end(), v) == fresh.end()) fresh.push_back(v);
    if (fresh.size() > NormalUpdate::kMaxBlockVertices) {  // too many neighbours for any block
      u.blocks.clear(), u.block_vertices.clear(), u.block_outputs.clear(), u.block_triangles.clear();
      return u;
    }
    if (blk.vertex_count + fresh.size() > NormalUpdate::kMaxBlockVertices) {
      close_block();
      --k;  // again, into the new block
      continue;
    }
    for (uint32_t v : fresh) {
      local_of[v] = blk.vertex_count++;
      u.block_vertices.push_back(v);
    }
    u.block_outputs.push_back({uint16_t(local_of[u.vertices[k]]), u.vertices[k]});
    ++blk.output_count;
    const uint32_t this_block = uint32_t(u.blocks.size());
    for (uint32_t i : incident[k])
      if (tri_block[i] != this_block) tri_block[i] = this_block, block_tris.push_back(i);
  }
  close_block();
  return u;
}

namespace {

// Four floats (x, y, z, 0) in one SSE register where there is SSE, the same
// arithmetic in plain floats elsewhere: the blocked normal refresh's unit.
// (Eigen's Vector4f::cross3 compiles, with GCC 12, to scalar pieces stored and
// reloaded whole, a store-forwarding stall per triangle; measured 2x slower
// than the triangle-list path, bench BM_NormalRefresh.)
#if defined(__SSE2__)
struct Float4 {
  __m128 v = _mm_setzero_ps();
  Float4() = default;
  explicit Float4(__m128 m) : v(m) {}
  explicit Float4(const Vec3& p) : v(_mm_set_ps(0.f, p.z(), p.y(), p.x())) {}
  Float4 operator-(const Float4& o) const { return Float4(_mm_sub_ps(v, o.v)); }
  Float4& operator+=(const Float4& o) { v = _mm_add_ps(v, o.v); return *this; }
  // v / |v|, or +Z for a zero vector (compute_normals' rule).
  Vec3 unit_or_z() const {
    const __m128 sq = _mm_mul_ps(v, v);
    const __m128 len2 = _mm_add_ps(_mm_add_ps(sq, _mm_shuffle_ps(sq, sq, _MM_SHUFFLE(3, 0, 2, 1))),
                                   _mm_shuffle_ps(sq, sq, _MM_SHUFFLE(3, 1, 0, 2)));  // x²+y²+z² in lane 0
    const __m128 len = _mm_sqrt_ps(_mm_shuffle_ps(len2, len2, 0));  // in every lane, w too
    if (!(_mm_cvtss_f32(len) > 0)) return Vec3::UnitZ();
    alignas(16) float f[4];
    _mm_store_ps(f, _mm_div_ps(v, len));
    return Vec3(f[0], f[1], f[2]);
  }
};
// a × b = (a · b.yzx − a.yzx · b).yzx
inline Float4 cross(const Float4& a, const Float4& b) {
  const __m128 a_yzx = _mm_shuffle_ps(a.v, a.v, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 b_yzx = _mm_shuffle_ps(b.v, b.v, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 c = _mm_sub_ps(_mm_mul_ps(a.v, b_yzx), _mm_mul_ps(a_yzx, b.v));
  return Float4(_mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 0, 2, 1)));
}
#else
struct Float4 {
  float x = 0, y = 0, z = 0;
  Float4() = default;
  explicit Float4(const Vec3& p) : x(p.x()), y(p.y()), z(p.z()) {}
  Float4 operator-(const Float4& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Float4& operator+=(const Float4& o) { x += o.x, y += o.y, z += o.z; return *this; }
  Vec3 unit_or_z() const {
    const Vec3 n(x, y, z);
    const float len = n.norm();
    return len > 0 ? Vec3(n / len) : Vec3(Vec3::UnitZ());
  }
 private:
  Float4(float a, float b, float c) : x(a), y(b), z(c) {}
  friend Float4 cross(const Float4& a, const Float4& b);
};
inline Float4 cross(const Float4& a, const Float4& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
#endif

}  // namespace

void update_normals(Mesh& mesh, const NormalUpdate& u) {
  if (mesh.normals.size() != mesh.positions.size()) {
    compute_normals(mesh);
    return;
  }
  // Runs every frame on the lid region (the same face normals, summed in the
  // same order, as compute_normals; the blocked path's vector cross product
  // may round differently in the last bit).
  Vec3* __restrict normals = mesh.normals.data();
  const Vec3* __restrict p = mesh.positions.data();
  if (!u.blocks.empty()) {
    // Per block: its vertices into a local array of 4-float vectors, the face
    // normals summed into a local buffer (the sums of vertices the block does
    // not own are partial and thrown away), then its own normals written out.
    std::array<Float4, NormalUpdate::kMaxBlockVertices> q, sum;
    for (const NormalUpdate::Block& blk : u.blocks) {
      const uint32_t* bv = u.block_vertices.data() + blk.first_vertex;
      for (uint32_t j = 0; j < blk.vertex_count; ++j) {
        q[j] = Float4(p[bv[j]]);
        sum[j] = Float4();
      }
      const std::array<uint16_t, 3>* tri = u.block_triangles.data() + blk.first_triangle;
      for (uint32_t i = 0; i < blk.triangle_count; ++i) {
        const Float4 a = q[tri[i][0]];
        const Float4 n = cross(q[tri[i][1]] - a, q[tri[i][2]] - a);  // |n| = 2·area
        sum[tri[i][0]] += n;
        sum[tri[i][1]] += n;
        sum[tri[i][2]] += n;
      }
      const NormalUpdate::Output* out = u.block_outputs.data() + blk.first_output;
      for (uint32_t j = 0; j < blk.output_count; ++j) normals[out[j].vertex] = sum[out[j].local].unit_or_z();
    }
    return;
  }
  const Triangle* tris = mesh.triangles.data();
  for (uint32_t v : u.vertices) normals[v] = Vec3::Zero();
  // Only the refreshed vertices accumulate; the others keep their normals.
  const size_t nt = u.triangles.size();
  for (size_t i = 0; i < nt; ++i) {
    const Triangle& t = tris[u.triangles[i]];
    const Vec3& a = p[t[0]];
    const Vec3 n = (p[t[1]] - a).cross(p[t[2]] - a);  // |n| = 2·area
    const uint8_t mask = u.corner_mask[i];
    if (mask & 1) normals[t[0]] += n;
    if (mask & 2) normals[t[1]] += n;
    if (mask & 4) normals[t[2]] += n;
  }
  for (uint32_t v : u.vertices) {
    const float len = normals[v].norm();
    normals[v] = len > 0 ? Vec3(normals[v] / len) : Vec3(Vec3::UnitZ());
  }
}

Result<void> validate_mesh(const Mesh& m) {
  std::ostringstream err;
  const size_t nv = m.positions.size();
  if (!m.normals.empty() && m.normals.size() != nv) return Error{"normals count differs from positions count"};
  if (!m.uvs.empty() && m.uvs.size() != nv) return Error{"uvs count differs from positions count"};
  if (!m.triangle_part.empty() && m.triangle_part.size() != m.triangles.size())
    return Error{"triangle_part count differs from triangle count"};
  if (!m.corner_uvs.empty() && m.corner_uvs.size() != 3 * m.triangles.size())
    return Error{"corner_uvs count differs from 3 x triangle count"};
  for (size_t i = 0; i < m.corner_uvs.size(); ++i)
    if (!m.corner_uvs[i].allFinite()) {
      err << "corner uv " << i << " is not finite";
      return Error{err.str()};
    }
  for (size_t v = 0; v < nv; ++v)
    if (!m.positions[v].allFinite()) {
      err << "vertex " << v << " has a non-finite coordinate";
      return Error{err.str()};
    }
  for (size_t f = 0; f < m.triangles.size(); ++f)
    for (uint32_t v : m.triangles[f])
      if (v >= nv) {
        err << "triangle " << f << " refers to vertex " << v << ", but there are only " << nv << " vertices";
        return Error{err.str()};
      }
  for (size_t f = 0; f < m.triangle_part.size(); ++f)
    if (m.triangle_part[f] >= std::max<size_t>(m.parts.size(), 1)) {
      err << "triangle " << f << " refers to part " << m.triangle_part[f] << ", but there are only "
          << m.parts.size() << " parts";
      return Error{err.str()};
    }
  return {};
}

}  // namespace palpebra
