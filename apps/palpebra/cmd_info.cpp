// `palpebra info`: what a head is made of: counts, parts, eyes.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "head_source.hpp"
#include "palpebra/auto_rig/eyeball_detection.hpp"

namespace palpebra::cli {

namespace {
struct InfoOptions {
  HeadOptions head;
  bool json = false;
};

int run_info(const InfoOptions& o) {
  Result<Mesh> mesh = load_head_mesh(o.head);
  if (!mesh) {
    std::fprintf(stderr, "palpebra info: %s\n", mesh.error().message.c_str());
    return 1;
  }
  const Mesh& m = *mesh;
  nlohmann::ordered_json j;
  j["head"] = o.head.head;
  j["vertices"] = m.vertex_count();
  j["triangles"] = m.triangle_count();
  std::vector<size_t> tris(std::max<size_t>(m.parts.size(), 1), 0);
  for (size_t f = 0; f < m.triangles.size(); ++f) ++tris[m.part_of(f)];
  j["parts"] = nlohmann::json::array();
  for (size_t p = 0; p < m.parts.size(); ++p)
    j["parts"].push_back({{"name", m.parts[p].name},
                          {"kind", part_kind_name(m.parts[p].kind)},
                          {"triangles", tris[p]},
                          {"vertices", m.vertices_of_part(static_cast<uint16_t>(p)).size()}});
  Result<std::array<Eyeball, 2>> eyes = detect_eyeballs(m);
  if (eyes) {
    for (const Eyeball& e : *eyes)
      j["eyes"][side_name(e.side)] = {{"centre_mm", {e.centre.x(), e.centre.y(), e.centre.z()}},
                                      {"radius_mm", e.radius_mm},
                                      {"primary_direction", {e.primary_direction.x(), e.primary_direction.y(), e.primary_direction.z()}},
                                      {"vertices", e.vertices.size()}};
  } else {
    j["eyes_error"] = eyes.error().message;
  }
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("head: %s\n%zu vertices, %zu triangles\nparts:\n", o.head.head.c_str(), m.vertex_count(),
              m.triangle_count());
  for (const auto& p : j["parts"])
    std::printf("  %-24s %-10s %7zu triangles %7zu vertices\n", p["name"].get<std::string>().c_str(),
                p["kind"].get<std::string>().c_str(), p["triangles"].get<size_t>(), p["vertices"].get<size_t>());
  if (eyes) {
    for (const Eyeball& e : *eyes)
      std::printf("%-5s eye: centre (%.2f, %.2f, %.2f) mm, radius %.2f mm, %zu vertices\n", side_name(e.side),
                  e.centre.x(), e.centre.y(), e.centre.z(), e.radius_mm, e.vertices.size());
  } else {
    std::printf("eyes: %s\n", eyes.error().message.c_str());
  }
  return 0;
}
}  // namespace

void add_info_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand("info", "Vertex and triangle counts, parts, eye centres and radii of a head");
  add_head_options(*sub, o->head);
  sub->add_flag("--json", o->json, "print JSON instead of text");
  sub->callback([o, &run] { run = [o] { return run_info(*o); }; });
}

}  // namespace palpebra::cli
