// docs/rig-file.schema.json matches the rig file's writer and reader
// (src/io/rig_file.cpp): every rig the project writes (the built-in head's own
// rig, its auto-rig, ICT's auto-rig) validates against it; dropping a key, or
// giving it the wrong type, is refused by the schema exactly when the reader
// refuses it; and, where Python's jsonschema is installed, a real draft 2020-12
// validator agrees.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ict_head.hpp"
#include "json_schema_check.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/io/rig_file.hpp"

using namespace palpebra;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
const fs::path kSchema = fs::path(PALPEBRA_SOURCE_DIR) / "docs/rig-file.schema.json";

json read_json(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return json::parse(s.str());
}

const test::JsonSchemaCheck& schema() {
  static const test::JsonSchemaCheck check(read_json(kSchema));
  return check;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += e + "\n";
  return s;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("palpebra_rig_schema_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// Writes the rig with the project's writer and reads the file back as JSON.
json written(const HeadRig& rig, const Mesh& mesh, const std::string& name) {
  const fs::path p = scratch(name);
  EXPECT_TRUE(io::write_rig_json(p, rig, mesh).ok());
  return read_json(p);
}

struct Written {
  std::string name;
  json doc;
  const Mesh* mesh;
};

std::vector<Written> every_written_rig() {
  static const Head builtin = make_builtin_head();
  std::vector<Written> out;
  out.push_back({"builtin_generated.rig.json", written(builtin.rig, builtin.mesh, "builtin_generated.rig.json"), &builtin.mesh});
  static const Result<HeadRig> auto_builtin = auto_rig(builtin.mesh);
  EXPECT_TRUE(auto_builtin.ok());
  if (auto_builtin.ok())
    out.push_back({"builtin_auto.rig.json", written(*auto_builtin, builtin.mesh, "builtin_auto.rig.json"), &builtin.mesh});
  if (const Head* ict = fs::exists(test::kIctHead) ? test::rigged_ict_head() : nullptr)
    out.push_back({"ict_auto.rig.json", written(ict->rig, ict->mesh, "ict_auto.rig.json"), &ict->mesh});
  return out;
}
}  // namespace

TEST(RigFileSchema, EveryRigTheProjectWritesValidates) {
  const auto rigs = every_written_rig();
  ASSERT_GE(rigs.size(), 2u);
  for (const Written& w : rigs) {
    const auto errors = schema().errors(w.doc);
    EXPECT_TRUE(errors.empty()) << w.name << ":\n" << joined(errors);
    // The writer writes every key the schema lists for an eye except the
    // optional crease row (written only when the rig has one).
    for (const char* side : {"left", "right"})
      for (const char* key : {"centre_mm", "radius_mm", "cornea_radius_mm", "cornea_diameter_mm", "primary_direction", "up",
                              "optical_axis", "eyeball_vertices", "upper_margin", "lower_margin", "attached"})
        EXPECT_TRUE(w.doc["eyes"][side].contains(key)) << w.name << ": eyes." << side << "." << key;
  }
  if (!fs::exists(test::kIctHead)) std::printf("note: ICT-FaceKit absent (../shared): its rig was not checked\n");
}

// The schema's "required" is the reader's: removing a key (at the top, in
// "mesh", in an eye) makes the schema refuse the file exactly when
// read_rig_json does; a string in place of any value is refused by both.
TEST(RigFileSchema, SchemaRefusesWhatTheReaderRefuses) {
  static const Head builtin = make_builtin_head();
  const json doc = written(builtin.rig, builtin.mesh, "builtin_for_mutations.rig.json");
  ASSERT_TRUE(schema().errors(doc).empty());
  ASSERT_TRUE(io::parse_rig_json(doc.dump(), "rig", builtin.mesh).ok());
  std::vector<json::json_pointer> fields;
  for (const auto& [k, _] : doc.items()) fields.emplace_back("/" + k);
  for (const auto& [k, _] : doc["mesh"].items()) fields.emplace_back("/mesh/" + k);
  fields.emplace_back("/eyes/left");
  for (const auto& [k, _] : doc["eyes"]["left"].items()) fields.emplace_back("/eyes/left/" + k);
  size_t required = 0;
  for (const json::json_pointer& f : fields) {
    json dropped = doc;
    dropped[f.parent_pointer()].erase(f.back());
    const bool schema_ok = schema().errors(dropped).empty();
    const bool reader_ok = io::parse_rig_json(dropped.dump(), "rig", builtin.mesh).ok();
    EXPECT_EQ(schema_ok, reader_ok) << "without " << f.to_string() << ": schema " << (schema_ok ? "accepts" : "refuses")
                                    << ", reader " << (reader_ok ? "accepts" : "refuses");
    required += !reader_ok;

    json wrong = doc;
    wrong[f] = "a string";
    EXPECT_FALSE(schema().errors(wrong).empty()) << f.to_string() << " as a string";
    EXPECT_FALSE(io::parse_rig_json(wrong.dump(), "rig", builtin.mesh).ok()) << f.to_string() << " as a string";
  }
  EXPECT_GE(required, 10u) << "format, version, eyes, mesh.vertices, the eye and 6 required eye keys";

  // Ranges: a radius out of [1, 100] mm, a short margin, a profile of 64 radii.
  for (const auto& [pointer, value] : std::vector<std::pair<std::string, json>>{
           {"/eyes/left/radius_mm", 0.012},
           {"/eyes/left/upper_margin", json::array({1, 2})},
           {"/eyes/left/globe_profile_mm", json(std::vector<double>(64, 12.0))},
           {"/eyes/left/attached", json::array({json::array({1, 2, 3})})},
           {"/eyes/left/centre_mm", json::array({1, 2})},
           {"/version", 2}}) {
    json bad = doc;
    bad[json::json_pointer(pointer)] = value;
    EXPECT_FALSE(schema().errors(bad).empty()) << pointer;
    EXPECT_FALSE(io::parse_rig_json(bad.dump(), "rig", builtin.mesh).ok()) << pointer;
  }
}

// A real validator (Python jsonschema, draft 2020-12) agrees on the written rigs.
TEST(RigFileSchema, PythonJsonschemaAgreesWhereInstalled) {
  if (std::system("python3 -c 'import jsonschema' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 with jsonschema not installed (Debian: python3-jsonschema); the C++ check above still ran";
  const auto rigs = every_written_rig();
  std::string files;
  for (const Written& w : rigs) files += " '" + scratch(w.name).string() + "'";
  const std::string script =
      "import json,sys,jsonschema\n"
      "s=json.load(open(sys.argv[1]))\n"
      "jsonschema.Draft202012Validator.check_schema(s)\n"
      "v=jsonschema.Draft202012Validator(s)\n"
      "bad=0\n"
      "for f in sys.argv[2:]:\n"
      "  for e in v.iter_errors(json.load(open(f))):\n"
      "    print(f, list(e.path), e.message[:200]); bad=1\n"
      "sys.exit(bad)\n";
  const fs::path py = scratch("validate.py");
  std::ofstream(py) << script;
  EXPECT_EQ(std::system(("python3 '" + py.string() + "' '" + kSchema.string() + "'" + files).c_str()), 0);
  // ... and refuses a rig without its lower margins.
  json broken = rigs.front().doc;
  broken["eyes"]["right"].erase("lower_margin");
  const fs::path bad = scratch("broken.rig.json");
  std::ofstream(bad) << broken.dump();
  EXPECT_NE(std::system(("python3 '" + py.string() + "' '" + kSchema.string() + "' '" + bad.string() + "' >/dev/null").c_str()),
            0);
}
