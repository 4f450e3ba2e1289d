// A head file's materials and textures (palpebra/io/mesh_materials.hpp).
#include "palpebra/io/mesh_materials.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "read_file.hpp"

namespace palpebra::io {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<std::string> mime_of(const std::filesystem::path& p) {
  const std::string e = lower(p.extension().string());
  if (e == ".png") return "image/png";
  if (e == ".jpg" || e == ".jpeg") return "image/jpeg";
  return std::nullopt;
}

// A path from a material file, resolved beside `base`: relative, never up.
Result<std::filesystem::path> beside(const std::filesystem::path& base, const std::string& file, const std::string& where) {
  const std::filesystem::path p(file);
  if (p.is_absolute()) return Error{where + ": '" + file + "' is absolute, expected a path relative to the file"};
  for (const auto& part : p)
    if (part == "..") return Error{where + ": '" + file + "' goes up with '..', expected a path inside the file's folder"};
  return base / p;
}

Result<EncodedImage> read_image(const std::filesystem::path& file, const std::string& where) {
  const std::optional<std::string> mime = mime_of(file);
  if (!mime) return Error{where + ": '" + file.string() + "': expected a .png or .jpg texture"};
  Result<std::string> bytes = detail::read_file_bytes(file);
  if (!bytes) return Error{where + ": " + bytes.error().message};
  return EncodedImage{*mime, std::move(*bytes)};
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

Result<void> read_mtl(const std::filesystem::path& mtl, std::vector<SourceMaterial>& out) {
  Result<std::string> text = detail::read_file_bytes(mtl);
  if (!text) return text.error();
  std::istringstream in(*text);
  SourceMaterial* cur = nullptr;
  size_t line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> w = words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string where = mtl.string() + ":" + std::to_string(line_no);
    const auto num = [&](size_t i) -> Result<double> {
      double v = 0;
      if (i >= w.size()) return Error{where + ": '" + w[0] + "' without a value, expected a number"};
      auto [p, ec] = std::from_chars(w[i].data(), w[i].data() + w[i].size(), v);
      if (ec != std::errc() || p != w[i].data() + w[i].size() || !std::isfinite(v))
        return Error{where + ": '" + w[i] + "' is not a number, expected a number after '" + w[0] + "'"};
      return v;
    };
    if (w[0] == "newmtl") {
      if (w.size() < 2) return Error{where + ": 'newmtl' without a name, expected 'newmtl <name>'"};
      out.emplace_back();
      cur = &out.back();
      cur->name = line.substr(line.find(w[1]));
      while (!cur->name.empty() && std::isspace(static_cast<unsigned char>(cur->name.back()))) cur->name.pop_back();
      continue;
    }
    if (!cur) continue;
    if (w[0] == "Kd") {
      for (size_t c = 0; c < 3; ++c) {
        Result<double> v = num(1 + c);
        if (!v) return v.error();
        cur->base_color[c] = std::clamp(*v, 0.0, 1.0);
      }
    } else if (w[0] == "d" || w[0] == "Tr") {
      Result<double> v = num(1);
      if (!v) return v.error();
      const double alpha = std::clamp(w[0] == "d" ? *v : 1.0 - *v, 0.0, 1.0);
      cur->base_color[3] = alpha;
      cur->alpha_mode = alpha < 1 ? "BLEND" : "OPAQUE";
    } else if (w[0] == "map_Kd" || w[0] == "norm" || w[0] == "map_Bump" || w[0] == "bump") {
      if (w.size() < 2) return Error{where + ": '" + w[0] + "' without a file, expected '" + w[0] + " <file>'"};
      Result<std::filesystem::path> file = beside(mtl.parent_path(), w.back(), where);
      if (!file) return file.error();
      Result<EncodedImage> img = read_image(*file, where);
      if (!img) return img.error();
      (w[0] == "map_Kd" ? cur->base_color_texture : cur->normal_texture) = std::move(*img);
    }
  }
  return {};
}

Result<std::vector<SourceMaterial>> obj_materials(const std::filesystem::path& obj) {
  Result<std::string> text = detail::read_file_bytes(obj);
  if (!text) return text.error();
  std::vector<SourceMaterial> out;
  std::istringstream in(*text);
  size_t line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.rfind("mtllib", 0) != 0) continue;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> w = words(line);
    const std::string where = obj.string() + ":" + std::to_string(line_no);
    for (size_t i = 1; i < w.size(); ++i) {
      Result<std::filesystem::path> mtl = beside(obj.parent_path(), w[i], where);
      if (!mtl) return mtl.error();
      if (Result<void> r = read_mtl(*mtl, out); !r) return Error{where + ": mtllib: " + r.error().message};
    }
  }
  return out;
}

// tinygltf hands every image's encoded bytes here; they are kept as they are.
bool keep_encoded(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                  int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

Result<std::vector<SourceMaterial>> gltf_materials(const std::filesystem::path& path) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(keep_encoded, nullptr);
  tinygltf::Model m;
  std::string err, warn;
  const bool binary = lower(path.extension().string()) == ".glb";
  const bool ok = binary ? loader.LoadBinaryFromFile(&m, &err, &warn, path.string())
                         : loader.LoadASCIIFromFile(&m, &err, &warn, path.string());
  if (!ok) return Error{path.string() + ": cannot read its materials: " + (err.empty() ? "unknown error" : err)};
  const auto image_of = [&](int texture, const std::string& where) -> Result<std::optional<EncodedImage>> {
    if (texture < 0) return std::optional<EncodedImage>{};
    if (size_t(texture) >= m.textures.size()) return Error{path.string() + ": " + where + ": texture index out of range"};
    const int source = m.textures[size_t(texture)].source;
    if (source < 0 || size_t(source) >= m.images.size()) return Error{path.string() + ": " + where + ": image index out of range"};
    const tinygltf::Image& img = m.images[size_t(source)];
    std::string mime = img.mimeType;
    if (mime.empty()) mime = mime_of(img.uri).value_or("");
    if (mime != "image/png" && mime != "image/jpeg")
      return Error{path.string() + ": " + where + ": image " + std::to_string(source) + " is '" + mime + "', expected image/png or image/jpeg"};
    return std::optional<EncodedImage>{EncodedImage{mime, std::string(img.image.begin(), img.image.end())}};
  };
  std::vector<SourceMaterial> out;
  for (size_t i = 0; i < m.materials.size(); ++i) {
    const tinygltf::Material& g = m.materials[i];
    const std::string where = "materials[" + std::to_string(i) + "]";
    SourceMaterial s;
    s.name = g.name;
    for (size_t c = 0; c < 4 && c < g.pbrMetallicRoughness.baseColorFactor.size(); ++c)
      s.base_color[c] = g.pbrMetallicRoughness.baseColorFactor[c];
    s.metallic = g.pbrMetallicRoughness.metallicFactor;
    s.roughness = g.pbrMetallicRoughness.roughnessFactor;
    s.alpha_mode = g.alphaMode.empty() ? "OPAQUE" : g.alphaMode;
    s.alpha_cutoff = g.alphaCutoff;
    s.double_sided = g.doubleSided;
    Result<std::optional<EncodedImage>> base = image_of(g.pbrMetallicRoughness.baseColorTexture.index, where + ".pbrMetallicRoughness.baseColorTexture");
    if (!base) return base.error();
    s.base_color_texture = std::move(*base);
    Result<std::optional<EncodedImage>> normal = image_of(g.normalTexture.index, where + ".normalTexture");
    if (!normal) return normal.error();
    s.normal_texture = std::move(*normal);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

Result<std::vector<SourceMaterial>> load_mesh_materials(const std::filesystem::path& path) {
  const std::string e = lower(path.extension().string());
  if (e == ".obj") return obj_materials(path);
  if (e == ".gltf" || e == ".glb") return gltf_materials(path);
  return Error{path.string() + ": no materials to read, expected .obj, .gltf or .glb"};
}

}  // namespace palpebra::io
