// glTF 2.0 reader: tinygltf parses, palpebra checks every accessor before reading.
//
// Order of checks: container (GLB header and chunks), JSON, uris (must stay in the
// file's folder), then tinygltf, then each primitive's accessors as they are read.
// See palpebra/io/gltf.hpp for the contract.
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "palpebra/io/gltf.hpp"
#include "nesting_depth.hpp"
#include "read_file.hpp"

namespace palpebra::io {

namespace {

using detail::quote;
using Mat4 = Eigen::Matrix4d;

uint32_t read_u32(std::string_view b, size_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;  // GLB is little-endian, as are the machines palpebra runs on
}

}  // namespace

namespace detail {
// "%2e%2e" -> "..", as tinygltf decodes uris before it opens them.
std::string percent_decoded(const std::string& uri) {
  std::string d;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      d += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      d += uri[i];
    }
  }
  return d;
}
}  // namespace detail

namespace {

// Refuses a uri that could reach outside the file's folder. Empty string: fine.
std::string uri_problem(const std::string& uri) {
  if (uri.rfind("data:", 0) == 0) return {};
  // Percent-decode so "%2e%2e" cannot hide "..".
  const std::string d = detail::percent_decoded(uri);
  if (d.empty()) return "is empty";
  if (d.find('\0') != std::string::npos) return "contains a NUL byte";
  if (d[0] == '/' || d[0] == '\\') return "is an absolute path";
  if (d.size() > 1 && d[1] == ':') return "is an absolute (drive) path";
  const size_t colon = d.find(':'), slash = d.find_first_of("/\\");
  if (colon != std::string::npos && (slash == std::string::npos || colon < slash)) return "names another scheme";
  size_t start = 0;
  while (start <= d.size()) {
    size_t end = d.find_first_of("/\\", start);
    if (end == std::string::npos) end = d.size();
    if (d.compare(start, end - start, "..") == 0) return "goes up with '..'";
    start = end + 1;
  }
  return {};
}

// Checks, in the raw JSON before tinygltf reads it: buffers[].uri and images[].uri
// stay inside the folder, and the references of primitives, accessors and buffer
// views point at existing objects.
Result<void> precheck_json(const std::string& json_text, const std::string& name, const std::filesystem::path& base_dir,
                           const LoadLimits& limits) {
  if (auto r = detail::check_nesting_depth(json_text, name, limits.max_nesting_depth); !r) return r;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const std::exception& e) {
    return Error{name + ": not valid JSON (" + e.what() + "), expected a glTF 2.0 document"};
  }
  if (!j.is_object()) return Error{name + ": the JSON is not an object, expected a glTF 2.0 document"};
  for (const char* list : {"buffers", "images"}) {
    auto it = j.find(list);
    if (it == j.end() || !it->is_array()) continue;
    for (size_t i = 0; i < it->size(); ++i) {
      const auto& item = (*it)[i];
      if (!item.is_object()) continue;
      auto u = item.find("uri");
      if (u == item.end()) continue;
      const std::string field = std::string(list) + "[" + std::to_string(i) + "].uri";
      if (!u->is_string()) return Error{name + ": " + field + " is not a string, expected a relative path or a data: URI"};
      const std::string uri = u->get<std::string>();
      if (std::string why = uri_problem(uri); !why.empty())
        return Error{name + ": " + field + ": " + quote(uri, 80) + " " + why +
                     ", expected a relative path inside the file's folder or a data: URI"};
      // An external buffer is a file too: the same size limit applies before tinygltf reads it.
      if (uri.rfind("data:", 0) != 0) {
        std::error_code ec;
        const std::filesystem::path file = base_dir / detail::percent_decoded(uri);
        if (std::string(list) == "buffers" && !std::filesystem::is_regular_file(file, ec))
          return Error{name + ": " + field + ": " + quote(uri, 80) +
                       " is missing, expected the buffer file in the glTF file's folder"};
        const auto size = std::filesystem::file_size(file, ec);
        if (!ec && size > limits.max_file_bytes)
          return Error{name + ": " + field + ": " +
                       over_limit(quote(uri, 80) + " has " + std::to_string(size) + " bytes", "file_bytes",
                                  limits.max_file_bytes)};
      }
    }
  }
  // References tinygltf would refuse without naming the field: check them here.
  auto count_of = [&](const char* list) -> size_t {
    auto it = j.find(list);
    return it != j.end() && it->is_array() ? it->size() : 0;
  };
  auto check_ref = [&](const nlohmann::json& value, const std::string& field, const char* list) -> Result<void> {
    const size_t n = count_of(list);
    if (!value.is_number_integer() || value.get<long long>() < 0 || static_cast<size_t>(value.get<long long>()) >= n)
      return Error{name + ": " + field + ": " + std::string(list).substr(0, std::strlen(list) - 1) + " " + value.dump() +
                   " does not exist, expected an index < " + std::to_string(n)};
    return {};
  };
  if (auto meshes = j.find("meshes"); meshes != j.end() && meshes->is_array())
    for (size_t m = 0; m < meshes->size(); ++m) {
      const auto& mesh = (*meshes)[m];
      if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
      for (size_t p = 0; p < mesh["primitives"].size(); ++p) {
        const auto& prim = mesh["primitives"][p];
        if (!prim.is_object()) continue;
        const std::string field = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
        if (prim.contains("indices"))
          if (auto r = check_ref(prim["indices"], field + ".indices", "accessors"); !r) return r;
        if (prim.contains("material"))
          if (auto r = check_ref(prim["material"], field + ".material", "materials"); !r) return r;
        if (prim.contains("attributes") && prim["attributes"].is_object())
          for (auto& [key, value] : prim["attributes"].items())
            if (auto r = check_ref(value, field + ".attributes." + key, "accessors"); !r) return r;
        if (prim.contains("targets") && prim["targets"].is_array())
          for (size_t k = 0; k < prim["targets"].size(); ++k)
            if (prim["targets"][k].is_object())
              for (auto& [key, value] : prim["targets"][k].items())
                if (auto r = check_ref(value, field + ".targets[" + std::to_string(k) + "]." + key, "accessors"); !r)
                  return r;
      }
    }
  if (auto accessors = j.find("accessors"); accessors != j.end() && accessors->is_array())
    for (size_t a = 0; a < accessors->size(); ++a)
      if ((*accessors)[a].is_object() && (*accessors)[a].contains("bufferView"))
        if (auto r = check_ref((*accessors)[a]["bufferView"], "accessors[" + std::to_string(a) + "].bufferView", "bufferViews"); !r)
          return r;
  if (auto accessors = j.find("accessors"); accessors != j.end() && accessors->is_array())
    for (size_t a = 0; a < accessors->size(); ++a) {
      const auto& acc = (*accessors)[a];
      if (!acc.is_object() || !acc.contains("sparse") || !acc["sparse"].is_object()) continue;
      for (const char* part : {"indices", "values"}) {
        const auto& sp = acc["sparse"];
        const std::string f = "accessors[" + std::to_string(a) + "].sparse." + part;
        if (!sp.contains(part) || !sp[part].is_object())
          return Error{name + ": " + f + " is missing, expected an object with a bufferView"};
        if (!sp[part].contains("bufferView"))
          return Error{name + ": " + f + ".bufferView is missing, expected a bufferView index"};
        if (auto r = check_ref(sp[part]["bufferView"], f + ".bufferView", "bufferViews"); !r) return r;
      }
    }
  if (auto views = j.find("bufferViews"); views != j.end() && views->is_array())
    for (size_t v = 0; v < views->size(); ++v)
      if ((*views)[v].is_object() && (*views)[v].contains("buffer"))
        if (auto r = check_ref((*views)[v]["buffer"], "bufferViews[" + std::to_string(v) + "].buffer", "buffers"); !r) return r;
  return {};
}

bool ignore_images(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // palpebra reads geometry only; never decode image data
}

class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, const std::string& name, double scale, const LoadLimits& limits)
      : m_(model), name_(name), scale_(scale), limits_(limits) {}

  Result<MeshWithTargets> run() {
    try {
      traverse_scene();
      Result<Mesh> mesh = finish();
      if (!mesh) return mesh.error();
      return MeshWithTargets{std::move(*mesh), std::move(targets_)};
    } catch (const Failure& f) {
      return Error{f.what()};
    } catch (const std::bad_alloc&) {
      return Error{name_ + ": out of memory, expected a smaller mesh"};
    }
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Failure(name_ + ": " + field + ": " + what);
  }

  void traverse_scene() {
    std::vector<int> roots;
    if (!m_.scenes.empty()) {
      int s = m_.defaultScene >= 0 ? m_.defaultScene : 0;
      if (s >= static_cast<int>(m_.scenes.size()))
        fail("scene", "index " + std::to_string(s) + " is out of range, expected < " + std::to_string(m_.scenes.size()));
      roots = m_.scenes[s].nodes;
      scene_field_ = "scenes[" + std::to_string(s) + "].nodes";
    } else {
      // No scene: every node that is nobody's child is a root.
      std::vector<char> is_child(m_.nodes.size(), 0);
      for (const auto& n : m_.nodes)
        for (int c : n.children)
          if (c >= 0 && c < static_cast<int>(is_child.size())) is_child[c] = 1;
      for (int i = 0; i < static_cast<int>(m_.nodes.size()); ++i)
        if (!is_child[i]) roots.push_back(i);
      scene_field_ = "nodes";
    }
    for (int r : roots) visit(r, Mat4::Identity(), scene_field_, 0);
  }

  Mat4 local_matrix(const tinygltf::Node& n, const std::string& field) const {
    Mat4 m = Mat4::Identity();
    if (!n.matrix.empty()) {
      if (n.matrix.size() != 16) fail(field + ".matrix", "has " + std::to_string(n.matrix.size()) + " numbers, expected 16");
      for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = n.matrix[i];  // column-major
    } else {
      Mat4 t = Mat4::Identity(), r = Mat4::Identity(), s = Mat4::Identity();
      if (!n.translation.empty()) {
        if (n.translation.size() != 3) fail(field + ".translation", "expected 3 numbers");
        t.block<3, 1>(0, 3) = Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]);
      }
      if (!n.rotation.empty()) {
        if (n.rotation.size() != 4) fail(field + ".rotation", "expected 4 numbers (x, y, z, w)");
        Eigen::Quaterniond q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
        if (!(q.norm() > 1e-12)) fail(field + ".rotation", "is a zero quaternion, expected a unit quaternion");
        r.block<3, 3>(0, 0) = q.normalized().toRotationMatrix();
      }
      if (!n.scale.empty()) {
        if (n.scale.size() != 3) fail(field + ".scale", "expected 3 numbers");
        s.diagonal().head<3>() = Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]);
      }
      m = t * r * s;
    }
    if (!m.allFinite()) fail(field, "transform has a non-finite number, expected finite numbers");
    return m;
  }

  void visit(int node, const Mat4& parent, const std::string& from, int depth) {
    const std::string field = "nodes[" + std::to_string(node) + "]";
    if (node < 0 || node >= static_cast<int>(m_.nodes.size()))
      fail(from, "node " + std::to_string(node) + " is out of range, expected < " + std::to_string(m_.nodes.size()));
    if (depth > 256 || on_path_.count(node)) fail(field + ".children", "the node hierarchy has a cycle, expected a tree");
    if (++visits_ > limits_.max_gltf_nodes)  // a DAG that reuses children can blow up exponentially
      fail(field + ".children", over_limit("more than " + std::to_string(limits_.max_gltf_nodes) + " node instances",
                                           "gltf_nodes", limits_.max_gltf_nodes));
    on_path_.insert(node);
    const tinygltf::Node& n = m_.nodes[node];
    const Mat4 world = parent * local_matrix(n, field);
    if (n.mesh >= 0) add_mesh(node, n.mesh, world, field);
    for (int c : n.children) visit(c, world, field + ".children", depth + 1);
    on_path_.erase(node);
  }

  const tinygltf::Accessor& accessor(int index, const std::string& field) const {
    if (index < 0 || index >= static_cast<int>(m_.accessors.size()))
      fail(field, "accessor " + std::to_string(index) + " does not exist, expected an index < " +
                      std::to_string(m_.accessors.size()));
    return m_.accessors[index];
  }

  static const char* type_name(int type) {
    switch (type) {
      case TINYGLTF_TYPE_SCALAR: return "SCALAR";
      case TINYGLTF_TYPE_VEC2: return "VEC2";
      case TINYGLTF_TYPE_VEC3: return "VEC3";
      case TINYGLTF_TYPE_VEC4: return "VEC4";
      default: return "another type";
    }
  }

  static int component_size(int ct) {
    switch (ct) {
      case TINYGLTF_COMPONENT_TYPE_BYTE:
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
      case TINYGLTF_COMPONENT_TYPE_SHORT:
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
      case TINYGLTF_COMPONENT_TYPE_INT:
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
      default: return 0;
    }
  }

  // Where each element of accessor `index` starts, after checking that every
  // byte it covers lies within its buffer view and buffer. nullptr base: no
  // buffer view (all zeros, as the spec says).
  struct View {
    const unsigned char* base = nullptr;
    size_t stride = 0;
    size_t count = 0;
  };
  View checked_view(int index, const std::string& field, int components, std::set<int> component_types,
                    const char* expected_types) const {
    const tinygltf::Accessor& a = accessor(index, field);
    const std::string acc = "accessor " + std::to_string(index);
    const int want_type = components == 1 ? TINYGLTF_TYPE_SCALAR : components == 2 ? TINYGLTF_TYPE_VEC2 : TINYGLTF_TYPE_VEC3;
    if (a.type != want_type)
      fail(field, acc + " has type " + type_name(a.type) + ", expected " + type_name(want_type));
    if (!component_types.count(a.componentType))
      fail(field, acc + " has componentType " + std::to_string(a.componentType) + ", expected " + expected_types);
    if (a.count == 0) fail(field, acc + " has count 0, expected at least 1");
    if (a.count > (size_t(1) << 31)) fail(field, acc + " has count " + std::to_string(a.count) + ", expected fewer than 2^31");
    const size_t elem = static_cast<size_t>(component_size(a.componentType) * components);
    View v;
    v.count = a.count;
    v.stride = elem;
    if (a.bufferView < 0) {
      // No buffer view: all zeros. Nothing bounds the count by the file's size, so cap it.
      if (a.count > (size_t(1) << 20))
        fail(field, acc + " has no bufferView and count " + std::to_string(a.count) + ", expected at most 2^20 zero elements");
      return v;
    }
    if (a.bufferView >= static_cast<int>(m_.bufferViews.size()))
      fail(field, acc + ".bufferView " + std::to_string(a.bufferView) + " does not exist, expected < " +
                      std::to_string(m_.bufferViews.size()));
    const tinygltf::BufferView& bv = m_.bufferViews[a.bufferView];
    const std::string bvs = "bufferViews[" + std::to_string(a.bufferView) + "]";
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m_.buffers.size()))
      fail(field, acc + ": " + bvs + ".buffer " + std::to_string(bv.buffer) + " does not exist, expected < " +
                      std::to_string(m_.buffers.size()));
    const tinygltf::Buffer& buf = m_.buffers[bv.buffer];
    if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset)
      fail(field, acc + ": " + bvs + " covers bytes " + std::to_string(bv.byteOffset) + ".." +
                      std::to_string(bv.byteOffset + bv.byteLength) + " of buffers[" + std::to_string(bv.buffer) +
                      "], expected them within its " + std::to_string(buf.data.size()) + " bytes");
    if (bv.byteStride != 0) {
      if (bv.byteStride < elem || bv.byteStride > 252 || bv.byteStride % static_cast<size_t>(component_size(a.componentType)) != 0)
        fail(field, acc + ": " + bvs + ".byteStride " + std::to_string(bv.byteStride) + ", expected 0 or " +
                        std::to_string(elem) + "..252 in whole components");
      v.stride = bv.byteStride;
    }
    if (a.byteOffset % static_cast<size_t>(component_size(a.componentType)) != 0)
      fail(field, acc + ".byteOffset " + std::to_string(a.byteOffset) + " is not a multiple of the component size, expected alignment");
    // Last byte read: byteOffset + stride * (count - 1) + elem, within the view.
    const unsigned long long need =
        static_cast<unsigned long long>(a.byteOffset) + static_cast<unsigned long long>(v.stride) * (a.count - 1) + elem;
    if (a.byteOffset > bv.byteLength || need > bv.byteLength)
      fail(field, acc + " reads " + std::to_string(need) + " bytes (byteOffset " + std::to_string(a.byteOffset) +
                      ", stride " + std::to_string(v.stride) + ", count " + std::to_string(a.count) + ") from " + bvs +
                      ", expected at most its byteLength " + std::to_string(bv.byteLength));
    v.base = buf.data.data() + bv.byteOffset + a.byteOffset;
    return v;
  }

  // The bytes [offset, offset + length) of buffer view `view`, checked to lie
  // within the view and its buffer; `what` names the field ("accessor 5 sparse.indices").
  const unsigned char* checked_bytes(int view, long long offset, size_t length, const std::string& field,
                                     const std::string& what) const {
    if (view < 0 || view >= static_cast<int>(m_.bufferViews.size()))
      fail(field, what + ".bufferView " + std::to_string(view) + " does not exist, expected an index < " +
                      std::to_string(m_.bufferViews.size()));
    const tinygltf::BufferView& bv = m_.bufferViews[view];
    const std::string bvs = "bufferViews[" + std::to_string(view) + "]";
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m_.buffers.size()))
      fail(field, what + ": " + bvs + ".buffer " + std::to_string(bv.buffer) + " does not exist, expected < " +
                      std::to_string(m_.buffers.size()));
    const tinygltf::Buffer& buf = m_.buffers[bv.buffer];
    if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset)
      fail(field, what + ": " + bvs + " covers bytes " + std::to_string(bv.byteOffset) + ".." +
                      std::to_string(bv.byteOffset + bv.byteLength) + " of buffers[" + std::to_string(bv.buffer) +
                      "], expected them within its " + std::to_string(buf.data.size()) + " bytes");
    if (offset < 0) fail(field, what + ".byteOffset " + std::to_string(offset) + " is negative, expected >= 0");
    if (static_cast<unsigned long long>(offset) + length > bv.byteLength)
      fail(field, what + " reads " + std::to_string(static_cast<unsigned long long>(offset) + length) +
                      " bytes (byteOffset " + std::to_string(offset) + ") from " + bvs +
                      ", expected at most its byteLength " + std::to_string(bv.byteLength));
    return buf.data.data() + bv.byteOffset + static_cast<size_t>(offset);
  }

  // A sparse accessor's substitutions (glTF 2.0 section 3.6.2.3): sparse.count
  // element indices, strictly increasing and below the accessor's count, and as
  // many replacement elements of `elem` bytes, tightly packed.
  struct Sparse {
    std::vector<uint32_t> indices;
    const unsigned char* values = nullptr;
  };
  Sparse checked_sparse(int index, const std::string& field, size_t elem) const {
    const tinygltf::Accessor& a = m_.accessors[index];
    const std::string acc = "accessor " + std::to_string(index) + " sparse";
    Sparse s;
    if (a.sparse.count < 1 || static_cast<size_t>(a.sparse.count) > a.count)
      fail(field, acc + ".count " + std::to_string(a.sparse.count) + ", expected 1.." + std::to_string(a.count) +
                      " (at most the accessor's count)");
    const size_t n = static_cast<size_t>(a.sparse.count);
    const int ict = a.sparse.indices.componentType;
    if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(field, acc + ".indices.componentType " + std::to_string(ict) +
                      ", expected 5121, 5123 or 5125 (unsigned byte, short or int)");
    const size_t isize = static_cast<size_t>(component_size(ict));
    if (a.sparse.indices.byteOffset % static_cast<int>(isize) != 0)
      fail(field, acc + ".indices.byteOffset " + std::to_string(a.sparse.indices.byteOffset) +
                      " is not a multiple of the component size, expected alignment");
    const unsigned char* ip =
        checked_bytes(a.sparse.indices.bufferView, a.sparse.indices.byteOffset, n * isize, field, acc + ".indices");
    s.values = checked_bytes(a.sparse.values.bufferView, a.sparse.values.byteOffset, n * elem, field, acc + ".values");
    s.indices.resize(n);
    for (size_t i = 0; i < n; ++i) {
      uint32_t x;
      if (isize == 1) {
        x = ip[i];
      } else if (isize == 2) {
        uint16_t h;
        std::memcpy(&h, ip + 2 * i, 2);
        x = h;
      } else {
        std::memcpy(&x, ip + 4 * i, 4);
      }
      if (x >= a.count)
        fail(field, acc + ".indices element " + std::to_string(i) + " is " + std::to_string(x) + ", expected < " +
                        std::to_string(a.count) + " (the accessor's count)");
      if (i > 0 && x <= s.indices[i - 1])
        fail(field, acc + ".indices element " + std::to_string(i) + " is " + std::to_string(x) + ", expected > " +
                        std::to_string(s.indices[i - 1]) + " (strictly increasing)");
      s.indices[i] = x;
    }
    return s;
  }

  // Float vectors (FLOAT, or normalized unsigned byte/short when `allow_normalized`),
  // with a sparse accessor's substitutions applied.
  template <int N>
  std::vector<Eigen::Matrix<double, N, 1>> read_floats(int index, const std::string& field, bool allow_normalized) const {
    std::set<int> types = {TINYGLTF_COMPONENT_TYPE_FLOAT};
    if (allow_normalized) types.insert({TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
    View v = checked_view(index, field, N, types, allow_normalized ? "5126 (FLOAT) or normalized 5121 / 5123" : "5126 (FLOAT)");
    const tinygltf::Accessor& a = m_.accessors[index];
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized)
      fail(field, "accessor " + std::to_string(index) + " has integer components that are not normalized, expected FLOAT or normalized");
    std::vector<Eigen::Matrix<double, N, 1>> out(v.count, Eigen::Matrix<double, N, 1>::Zero());
    const auto element = [&](size_t i, const unsigned char* p) {
      for (int c = 0; c < N; ++c) {
        double x;
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
          float f;
          std::memcpy(&f, p + 4 * c, 4);
          x = f;
        } else if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
          x = p[c] / 255.0;
        } else {
          uint16_t s;
          std::memcpy(&s, p + 2 * c, 2);
          x = s / 65535.0;
        }
        if (!std::isfinite(x))
          fail(field, "accessor " + std::to_string(index) + " element " + std::to_string(i) + " component " +
                          std::to_string(c) + " is " + (std::isnan(x) ? "NaN" : "infinite") + ", expected finite numbers");
        out[i][c] = x;
      }
    };
    if (v.base)
      for (size_t i = 0; i < v.count; ++i) element(i, v.base + i * v.stride);
    if (a.sparse.isSparse) {
      const size_t elem = static_cast<size_t>(component_size(a.componentType) * N);
      const Sparse sp = checked_sparse(index, field, elem);
      for (size_t k = 0; k < sp.indices.size(); ++k) element(sp.indices[k], sp.values + k * elem);
    }
    return out;
  }

  std::vector<uint32_t> read_indices(int index, const std::string& field, size_t vertex_count) const {
    View v = checked_view(index, field, 1,
                          {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                          "5121, 5123 or 5125 (unsigned byte, short or int)");
    const tinygltf::Accessor& a = m_.accessors[index];
    if (a.sparse.isSparse)
      fail(field, "accessor " + std::to_string(index) + " is sparse, expected a plain (non-sparse) accessor for indices");
    if (!v.base) fail(field, "accessor " + std::to_string(index) + " has no bufferView, expected index data");
    std::vector<uint32_t> out(v.count);
    for (size_t i = 0; i < v.count; ++i) {
      const unsigned char* p = v.base + i * v.stride;
      uint32_t x;
      if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
        x = p[0];
      } else if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
        uint16_t s;
        std::memcpy(&s, p, 2);
        x = s;
      } else {
        std::memcpy(&x, p, 4);
      }
      if (x >= vertex_count)
        fail(field, "accessor " + std::to_string(index) + " element " + std::to_string(i) + " is vertex " +
                        std::to_string(x) + ", expected < " + std::to_string(vertex_count) + " (the POSITION count)");
      out[i] = x;
    }
    return out;
  }

  uint16_t part_for(const tinygltf::Primitive& prim, const tinygltf::Mesh& mesh, int mesh_index, const std::string& field) {
    std::string pname;
    PartKind kind = PartKind::other;
    bool have_kind = false;
    if (prim.material >= 0) {
      if (prim.material >= static_cast<int>(m_.materials.size()))
        fail(field + ".material", "material " + std::to_string(prim.material) + " does not exist, expected < " +
                                      std::to_string(m_.materials.size()));
      const tinygltf::Material& mat = m_.materials[prim.material];
      pname = mat.name;
      if (mat.extras.IsObject() && mat.extras.Has("palpebra_part_kind")) {
        const tinygltf::Value& k = mat.extras.Get("palpebra_part_kind");
        for (int i = 0; k.IsString() && i <= static_cast<int>(PartKind::other); ++i)
          if (k.Get<std::string>() == part_kind_name(static_cast<PartKind>(i))) {
            kind = static_cast<PartKind>(i);
            have_kind = true;
          }
      }
      if (pname.empty()) pname = "material" + std::to_string(prim.material);
    } else {
      pname = !mesh.name.empty() ? mesh.name : "mesh" + std::to_string(mesh_index);
    }
    if (!have_kind) kind = part_kind_from_name(pname);
    int found = mesh_.find_part(pname);
    if (found >= 0) return static_cast<uint16_t>(found);
    if (mesh_.parts.size() >= std::numeric_limits<uint16_t>::max())
      fail(field, "too many parts, expected at most 65535 materials");
    return mesh_.add_part(pname, kind);
  }

  void add_mesh(int node, int mesh_index, const Mat4& world, const std::string& node_field) {
    if (mesh_index >= static_cast<int>(m_.meshes.size()))
      fail(node_field + ".mesh", "mesh " + std::to_string(mesh_index) + " does not exist, expected < " +
                                     std::to_string(m_.meshes.size()));
    const tinygltf::Mesh& mesh = m_.meshes[mesh_index];
    const Eigen::Matrix3d normal_matrix = world.block<3, 3>(0, 0).inverse().transpose();
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& prim = mesh.primitives[p];
      const std::string field = "meshes[" + std::to_string(mesh_index) + "].primitives[" + std::to_string(p) + "]";
      const std::string label = (mesh.name.empty() ? "" : "mesh " + quote(mesh.name) + ", ");
      if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES)
        fail(field + ".mode", label + "mode " + std::to_string(prim.mode) + " is not supported, expected 4 (TRIANGLES)");
      auto attr = [&](const char* key) {
        auto it = prim.attributes.find(key);
        return it == prim.attributes.end() ? -1 : it->second;
      };
      const int pos = attr("POSITION"), nrm = attr("NORMAL"), uv = attr("TEXCOORD_0");
      if (pos < 0) fail(field + ".attributes", label + "no POSITION attribute, expected one");
      const std::string afield = field + ".attributes.";
      // One vertex block per (node, POSITION, NORMAL, TEXCOORD_0): shared accessors stay welded.
      auto key = std::make_tuple(node, pos, nrm, uv);
      auto it = blocks_.find(key);
      uint32_t base;
      size_t count;
      if (it != blocks_.end()) {
        std::tie(base, count) = it->second;
        if (const auto& [first, targets] = block_targets_.at(key); *targets != prim.targets)
          fail(field + ".targets", label + "its morph targets differ from those of primitives[" + std::to_string(first) +
                                       "], which shares its POSITION accessor, expected the same targets");
      } else {
        // The limit before reading, so a huge (zero-filled) accessor costs nothing.
        const size_t declared = accessor(pos, afield + "POSITION").count;
        if (mesh_.positions.size() + declared > limits_.max_vertices)
          fail(afield + "POSITION", over_limit(std::to_string(mesh_.positions.size() + declared) + " vertices in all",
                                               "vertices", limits_.max_vertices));
        auto positions = read_floats<3>(pos, afield + "POSITION", false);
        count = positions.size();
        if (mesh_.positions.size() + count > limits_.max_vertices)
          fail(afield + "POSITION", over_limit(std::to_string(mesh_.positions.size() + count) + " vertices in all",
                                               "vertices", limits_.max_vertices));
        if (mesh_.positions.size() + count > std::numeric_limits<uint32_t>::max() / 2)
          fail(afield + "POSITION", "too many vertices in all, expected fewer than 2^31");
        base = static_cast<uint32_t>(mesh_.positions.size());
        for (const auto& q : positions) {
          Eigen::Vector3d w = (world * q.homogeneous()).head<3>() * scale_;
          if (!w.allFinite() || w.cwiseAbs().maxCoeff() > std::numeric_limits<float>::max())
            fail(afield + "POSITION", "a transformed position is out of float range, expected finite positions");
          mesh_.positions.push_back(w.cast<float>());
        }
        if (nrm >= 0) {
          auto normals = read_floats<3>(nrm, afield + "NORMAL", false);
          if (normals.size() != count)
            fail(afield + "NORMAL", "accessor " + std::to_string(nrm) + " has count " + std::to_string(normals.size()) +
                                        ", expected " + std::to_string(count) + " (the POSITION count)");
          normals_.resize(base, Vec3::Zero());
          for (const auto& n : normals) {
            Eigen::Vector3d w = normal_matrix * n;
            double len = w.norm();
            normals_.push_back(std::isfinite(len) && len > 0 ? Vec3((w / len).cast<float>()) : Vec3(Vec3::UnitZ()));
          }
        } else {
          missing_normals_ = true;
        }
        if (uv >= 0) {
          auto uvs = read_floats<2>(uv, afield + "TEXCOORD_0", true);
          if (uvs.size() != count)
            fail(afield + "TEXCOORD_0", "accessor " + std::to_string(uv) + " has count " + std::to_string(uvs.size()) +
                                            ", expected " + std::to_string(count) + " (the POSITION count)");
          uvs_.resize(base, Vec2::Zero());
          for (const auto& t : uvs) uvs_.push_back(t.cast<float>());
        }
        blocks_.emplace(key, std::make_pair(base, count));
        block_targets_.emplace(key, std::make_pair(p, &prim.targets));
        add_targets(mesh, prim, base, count, world, field);
      }
      std::vector<uint32_t> idx;
      if (prim.indices >= 0) {
        idx = read_indices(prim.indices, field + ".indices", count);
      } else {
        idx.resize(count);
        for (size_t i = 0; i < count; ++i) idx[i] = static_cast<uint32_t>(i);
      }
      if (idx.size() % 3 != 0)
        fail(prim.indices >= 0 ? field + ".indices" : afield + "POSITION",
             label + std::to_string(idx.size()) + " vertices, expected a multiple of 3 (TRIANGLES)");
      if (mesh_.triangles.size() + idx.size() / 3 > limits_.max_triangles)
        fail(prim.indices >= 0 ? field + ".indices" : afield + "POSITION",
             over_limit(std::to_string(mesh_.triangles.size() + idx.size() / 3) + " triangles in all", "triangles",
                        limits_.max_triangles));
      const uint16_t part = part_for(prim, mesh, mesh_index, field);
      const bool mirrored = world.block<3, 3>(0, 0).determinant() < 0;  // keep outward winding
      for (size_t i = 0; i + 2 < idx.size(); i += 3) {
        Triangle t{base + idx[i], base + idx[i + 1], base + idx[i + 2]};
        if (mirrored) std::swap(t[1], t[2]);
        mesh_.triangles.push_back(t);
        mesh_.triangle_part.push_back(part);
      }
    }
  }

  // The POSITION morph targets of a new vertex block (vertices base..base+count-1),
  // by name: the mesh's extras.targetNames[k] when given, else "target<k>". Targets
  // of one name from several blocks are one target. Deltas are transformed like
  // the positions, without the translation; only the moving vertices are kept.
  void add_targets(const tinygltf::Mesh& mesh, const tinygltf::Primitive& prim, uint32_t base, size_t count,
                   const Mat4& world, const std::string& field) {
    const Eigen::Matrix3d linear = world.block<3, 3>(0, 0) * scale_;
    for (size_t k = 0; k < prim.targets.size(); ++k) {
      const std::string tfield = field + ".targets[" + std::to_string(k) + "]";
      std::string name = "target" + std::to_string(k);
      if (mesh.extras.IsObject() && mesh.extras.Has("targetNames")) {
        const tinygltf::Value& names = mesh.extras.Get("targetNames");
        if (names.IsArray() && k < names.ArrayLen() && names.Get(static_cast<int>(k)).IsString())
          name = names.Get(static_cast<int>(k)).Get<std::string>();
      }
      auto found = target_of_name_.find(name);
      if (found == target_of_name_.end()) {
        found = target_of_name_.emplace(name, targets_.size()).first;
        targets_.push_back(MorphTarget{name, {}, {}});
      }
      auto it = prim.targets[k].find("POSITION");
      if (it == prim.targets[k].end()) continue;  // NORMAL / TANGENT deltas only: palpebra computes normals
      const std::string afield = tfield + ".POSITION";
      const size_t declared = accessor(it->second, afield).count;
      if (declared != count)
        fail(afield, "accessor " + std::to_string(it->second) + " has count " + std::to_string(declared) + ", expected " +
                         std::to_string(count) + " (the POSITION count)");
      const auto deltas = read_floats<3>(it->second, afield, false);
      MorphTarget& t = targets_[found->second];
      for (size_t i = 0; i < deltas.size(); ++i) {
        if (deltas[i].isZero(0)) continue;
        const Eigen::Vector3d d = linear * deltas[i];
        if (!d.allFinite() || d.cwiseAbs().maxCoeff() > std::numeric_limits<float>::max())
          fail(afield, "a transformed delta is out of float range, expected finite deltas");
        t.vertices.push_back(base + static_cast<uint32_t>(i));
        t.deltas.push_back(d.cast<float>());
      }
    }
  }

  Result<Mesh> finish() {
    if (mesh_.triangles.empty())
      return Error{name_ + ": " + scene_field_ + ": no triangles in the scene, expected at least one mesh primitive"};
    const size_t nv = mesh_.positions.size();
    if (!uvs_.empty()) {
      uvs_.resize(nv, Vec2::Zero());
      mesh_.uvs = std::move(uvs_);
    }
    if (!missing_normals_ && !normals_.empty()) {
      normals_.resize(nv, Vec3::UnitZ());
      mesh_.normals = std::move(normals_);
    } else {
      compute_normals(mesh_);
    }
    return std::move(mesh_);
  }

  const tinygltf::Model& m_;
  const std::string& name_;
  double scale_;
  LoadLimits limits_;
  std::string scene_field_;
  std::set<int> on_path_;
  size_t visits_ = 0;
  std::map<std::tuple<int, int, int, int>, std::pair<uint32_t, size_t>> blocks_;
  // The primitive that made each block, and its targets (the others must have the same).
  std::map<std::tuple<int, int, int, int>, std::pair<size_t, const std::vector<std::map<std::string, int>>*>> block_targets_;
  std::vector<MorphTarget> targets_;
  std::map<std::string, size_t> target_of_name_;
  Mesh mesh_;
  std::vector<Vec3> normals_;
  std::vector<Vec2> uvs_;
  bool missing_normals_ = false;
};

}  // namespace

Result<Mesh> parse_gltf(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir,
                        const MeshLoadOptions& options) {
  Result<MeshWithTargets> r = parse_gltf_with_targets(bytes, name, base_dir, options);
  if (!r) return r.error();
  return std::move(r->mesh);
}

Result<MeshWithTargets> parse_gltf_with_targets(std::string_view bytes, const std::string& name,
                                                const std::filesystem::path& base_dir, const MeshLoadOptions& options) {
  if (bytes.size() > options.limits.max_file_bytes)
    return Error{name + ": " + over_limit("the file has " + std::to_string(bytes.size()) + " bytes", "file_bytes",
                                          options.limits.max_file_bytes)};
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    return Error{name + ": the file is larger than 4 GiB, expected a smaller glTF"};
  const bool binary = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  std::string json_text;
  if (binary) {
    if (bytes.size() < 20) return Error{name + ": truncated GLB header (" + std::to_string(bytes.size()) + " bytes), expected at least 20"};
    const uint32_t version = read_u32(bytes, 4), length = read_u32(bytes, 8);
    if (version != 2) return Error{name + ": GLB version " + std::to_string(version) + ", expected 2"};
    if (length < 20)
      return Error{name + ": GLB header says the file has " + std::to_string(length) +
                   " bytes, expected at least 20 (a header and a JSON chunk)"};
    if (length > bytes.size())
      return Error{name + ": GLB header says " + std::to_string(length) + " bytes but the file has " +
                   std::to_string(bytes.size()) + ", expected a complete file"};
    const uint32_t chunk = read_u32(bytes, 12), type = read_u32(bytes, 16);
    if (type != 0x4E4F534Au) return Error{name + ": the first GLB chunk is not JSON, expected chunk type 'JSON'"};
    if (chunk > length - 20) return Error{name + ": the GLB JSON chunk runs past the end of the file, expected a complete file"};
    json_text.assign(bytes.data() + 20, chunk);
  } else {
    size_t i = bytes.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // tolerate a UTF-8 byte order mark
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    if (i == bytes.size() || bytes[i] != '{')
      return Error{name + ": does not look like glTF, expected a JSON object (.gltf) or the GLB magic 'glTF' (.glb)"};
    const size_t bom = bytes.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
    json_text.assign(bytes.data() + bom, bytes.size() - bom);
  }
  if (auto r = precheck_json(json_text, name, base_dir, options.limits); !r) return r.error();

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&ignore_images, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    const std::string dir = base_dir.empty() ? std::string(".") : base_dir.string();
    if (binary)
      ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                       static_cast<unsigned int>(bytes.size()), dir);
    else
      ok = loader.LoadASCIIFromString(&model, &err, &warn, json_text.data(), static_cast<unsigned int>(json_text.size()), dir);
  } catch (const std::exception& e) {
    return Error{name + ": glTF parse failed (" + std::string(e.what()) + "), expected a valid glTF 2.0 file"};
  }
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    for (char& c : err)
      if (c == '\n') c = ';';
    return Error{name + ": not a valid glTF 2.0 file: " + (err.empty() ? std::string("tinygltf refused it") : err)};
  }
  const double scale = millimetres_per(options.units.value_or(Units::m));
  return GltfReader(model, name, scale, options.limits).run();
}

Result<MeshWithTargets> load_gltf_with_targets(const std::filesystem::path& path, const MeshLoadOptions& options) {
  auto bytes = detail::read_file_bytes(path, options.limits.max_file_bytes);
  if (!bytes) return bytes.error();
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".glb" && (bytes->size() < 4 || bytes->compare(0, 4, "glTF") != 0))
    return Error{path.string() + ": not a GLB file (bad magic), expected the 4 bytes 'glTF' at the start"};
  return parse_gltf_with_targets(*bytes, path.string(), path.parent_path(), options);
}

Result<Mesh> load_gltf(const std::filesystem::path& path, const MeshLoadOptions& options) {
  Result<MeshWithTargets> r = load_gltf_with_targets(path, options);
  if (!r) return r.error();
  return std::move(r->mesh);
}

}  // namespace palpebra::io
