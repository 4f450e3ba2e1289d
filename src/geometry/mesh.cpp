// Mesh bookkeeping, part kinds and vertex normals.
#include "palpebra/geometry/mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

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

uint32_t append_mesh(Mesh& mesh, const Mesh& other) {
  const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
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
  // Blocks: each refreshed vertex's entry, its block, and per block the
  // triangles touching it in the order of `triangles` (so every normal is
  // summed in the same order as without blocks: the same bits).
  constexpr uint32_t none = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> entry(mesh.positions.size(), none);
  for (uint32_t i = 0; i < u.vertices.size(); ++i) entry[u.vertices[i]] = i;
  const uint32_t nb = uint32_t((u.vertices.size() + NormalUpdate::kBlock - 1) / NormalUpdate::kBlock);
  std::vector<std::vector<uint32_t>> block_tris(nb);
  for (uint32_t i = 0; i < u.triangles.size(); ++i) {
    const Triangle& t = mesh.triangles[u.triangles[i]];
    uint32_t last = none;
    for (int c = 0; c < 3; ++c) {
      if (!(u.corner_mask[i] & (1 << c))) continue;
      const uint32_t b = entry[t[c]] / NormalUpdate::kBlock;
      if (b != last && (block_tris[b].empty() || block_tris[b].back() != i)) block_tris[b].push_back(i);
      last = b;
    }
  }
  for (uint32_t b = 0; b < nb; ++b) {
    NormalUpdate::Block blk;
    blk.first_vertex = b * NormalUpdate::kBlock;
    blk.vertex_count = std::min<uint32_t>(NormalUpdate::kBlock, uint32_t(u.vertices.size()) - blk.first_vertex);
    blk.first_triangle = uint32_t(u.block_corners.size());
    blk.triangle_count = uint32_t(block_tris[b].size());
    for (uint32_t i : block_tris[b]) {
      const Triangle& t = mesh.triangles[u.triangles[i]];
      std::array<uint16_t, 3> slot;
      for (int c = 0; c < 3; ++c) {
        const uint32_t e = (u.corner_mask[i] & (1 << c)) ? entry[t[c]] : none;
        slot[c] = e != none && e / NormalUpdate::kBlock == b ? uint16_t(e - blk.first_vertex) : uint16_t(NormalUpdate::kBlock);
      }
      u.block_corners.push_back(t);
      u.block_slots.push_back(slot);
    }
    u.blocks.push_back(blk);
  }
  return u;
}

void update_normals(Mesh& mesh, const NormalUpdate& u) {
  if (mesh.normals.size() != mesh.positions.size()) {
    compute_normals(mesh);
    return;
  }
  // Runs every frame on the lid region: raw pointers and the face normal
  // written out here so the compiler keeps it all in registers (the same
  // arithmetic, in the same order, as compute_normals).
  Vec3* __restrict normals = mesh.normals.data();
  const Vec3* __restrict p = mesh.positions.data();
  if (!u.blocks.empty()) {
    // Per block: sum into a local buffer (slot kBlock takes the corners of
    // other blocks and is thrown away), then normalise and write out.
    std::array<Vec3, NormalUpdate::kBlock + 1> sum;
    sum[NormalUpdate::kBlock] = Vec3::Zero();
    const uint32_t* vertices = u.vertices.data();
    for (const NormalUpdate::Block& blk : u.blocks) {
      for (uint32_t i = 0; i < blk.vertex_count; ++i) sum[i] = Vec3::Zero();
      const Triangle* corners = u.block_corners.data() + blk.first_triangle;
      const std::array<uint16_t, 3>* slots = u.block_slots.data() + blk.first_triangle;
      for (uint32_t i = 0; i < blk.triangle_count; ++i) {
        const Triangle& t = corners[i];
        const Vec3& a = p[t[0]];
        const Vec3 n = (p[t[1]] - a).cross(p[t[2]] - a);  // |n| = 2·area
        sum[slots[i][0]] += n;
        sum[slots[i][1]] += n;
        sum[slots[i][2]] += n;
      }
      for (uint32_t i = 0; i < blk.vertex_count; ++i) {
        const float len = sum[i].norm();
        normals[vertices[blk.first_vertex + i]] = len > 0 ? Vec3(sum[i] / len) : Vec3(Vec3::UnitZ());
      }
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

std::string validate_mesh(const Mesh& m) {
  std::ostringstream err;
  const size_t nv = m.positions.size();
  if (!m.normals.empty() && m.normals.size() != nv) return "normals count differs from positions count";
  if (!m.uvs.empty() && m.uvs.size() != nv) return "uvs count differs from positions count";
  if (!m.triangle_part.empty() && m.triangle_part.size() != m.triangles.size())
    return "triangle_part count differs from triangle count";
  for (size_t v = 0; v < nv; ++v)
    if (!m.positions[v].allFinite()) {
      err << "vertex " << v << " has a non-finite coordinate";
      return err.str();
    }
  for (size_t f = 0; f < m.triangles.size(); ++f)
    for (uint32_t v : m.triangles[f])
      if (v >= nv) {
        err << "triangle " << f << " refers to vertex " << v << ", but there are only " << nv << " vertices";
        return err.str();
      }
  for (size_t f = 0; f < m.triangle_part.size(); ++f)
    if (m.triangle_part[f] >= std::max<size_t>(m.parts.size(), 1)) {
      err << "triangle " << f << " refers to part " << m.triangle_part[f] << ", but there are only "
          << m.parts.size() << " parts";
      return err.str();
    }
  return {};
}

}  // namespace palpebra
