// `palpebra dataset` end to end (docs/dataset.md): deterministic by sample (the
// union of shards is a one-process run byte for byte), restartable (a re-run
// redoes exactly the incomplete samples), --verify finds damaged and missing
// files, bad input is an error naming what is wrong, and --sequence clips run
// the behaviour engine with a record per frame. The built-in head, tiny images.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"
#include "palpebra/dataset/sample_variation.hpp"

namespace palpebra::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Every file under `dir` (relative path -> bytes).
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return out;
}

const std::string kArgs = "dataset --head builtin --count 6 --size 64x48 --camera left-eye --seed 5";

// The one-process reference run, made once for the suite.
const fs::path& reference() {
  static const fs::path dir = [] {
    const fs::path d = cli_scratch("dataset_reference");
    fs::remove_all(d);
    const CliRun r = run_cli(kArgs + " --out " + shell_quoted(d));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

// Contract (issue 22 item 2): a sample's bytes depend only on (seed, index):
// three shards, run one after the other into one folder, give exactly the
// files of one process, byte for byte; and so do two shards in two folders
// merged.
TEST(DatasetCommand, UnionOfShardsEqualsOneProcess) {
  const auto want = tree(reference());
  ASSERT_EQ(want.size(), 1u + 6u * 3u);  // dataset.json, and per sample image, mask, record
  const fs::path d = cli_scratch("dataset_shards");
  fs::remove_all(d);
  for (const char* s : {"2/3", "0/3", "1/3"}) {
    const CliRun r = run_cli(kArgs + " --shard " + s + " --out " + shell_quoted(d));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_TRUE(tree(d) == want);
  std::map<std::string, std::string> merged;
  for (const char* s : {"0/2", "1/2"}) {
    const fs::path part = cli_scratch(std::string("dataset_half_") + s[0]);
    fs::remove_all(part);
    ASSERT_EQ(run_cli(kArgs + " --shard " + s + " --out " + shell_quoted(part)).exit_code, 0);
    for (auto& [k, v] : tree(part)) merged[k] = v;
  }
  EXPECT_TRUE(merged == want);
}

// Contract (items 1, 2): with --heads, each sample draws its head from (seed,
// index); the renderer switches heads between samples (the mesh uploaded again,
// the rig and engine loaded once), and still the union of shards equals one
// process byte for byte. The list: the built-in head and the shipped scan.
TEST(DatasetCommand, MixedHeadsAreDeterministicBySample) {
  const fs::path heads = cli_scratch("two_heads.txt");
  std::ofstream(heads) << "builtin\ndefault   # the shipped scan\n";
  const std::string args = "dataset --heads " + shell_quoted(heads) + " --count 6 --size 48x32 --seed 4";
  const fs::path one = cli_scratch("dataset_heads_one"), parts = cli_scratch("dataset_heads_shards");
  fs::remove_all(one);
  fs::remove_all(parts);
  ASSERT_EQ(run_cli(args + " --out " + shell_quoted(one)).exit_code, 0);
  for (const char* s : {"1/2", "0/2"}) ASSERT_EQ(run_cli(args + " --shard " + s + " --out " + shell_quoted(parts)).exit_code, 0);
  EXPECT_TRUE(tree(one) == tree(parts));
  std::set<std::string> names;
  for (int i = 0; i < 6; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "samples/%08d.json", i);
    names.insert(json::parse(slurp(one / name))["head"]["name"].get<std::string>());
  }
  EXPECT_EQ(names, (std::set<std::string>{"builtin", "default"}));
}

// Contract (item 3): a re-run skips complete samples and redoes the rest: a
// sample whose record is missing (killed before its record) and one whose
// image was damaged are made again, the same bytes; a killed writer's
// temporary file is cleared.
TEST(DatasetCommand, ReRunRedoesOnlyIncompleteSamples) {
  const fs::path d = cli_scratch("dataset_rerun");
  fs::remove_all(d);
  fs::copy(reference(), d, fs::copy_options::recursive);
  fs::remove(d / "samples/00000002.json");
  {
    std::string png = slurp(d / "samples/00000004.png");
    png[png.size() / 2] ^= 0x5A;
    std::ofstream(d / "samples/00000004.png", std::ios::binary) << png;
  }
  std::ofstream(d / "samples/.00000002.png.tmp99999") << "partial";
  const CliRun r = run_cli(kArgs + " --out " + shell_quoted(d));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote 2 samples, 4 already complete"), std::string::npos) << r.err;
  EXPECT_TRUE(tree(d) == tree(reference()));
}

// Contract (item 3): --verify checks every record against its files: a
// damaged image (same size, other bytes), a deleted mask and a missing record
// are each listed, and the exit code is 1; a whole set passes with 0.
TEST(DatasetCommand, VerifyListsDamagedAndMissing) {
  const CliRun ok = run_cli("dataset --verify " + shell_quoted(reference()));
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("6 complete, 0 missing, 0 damaged"), std::string::npos) << ok.out;
  const fs::path d = cli_scratch("dataset_verify");
  fs::remove_all(d);
  fs::copy(reference(), d, fs::copy_options::recursive);
  std::string png = slurp(d / "samples/00000001.png");
  png[png.size() / 3] ^= 0x01;
  std::ofstream(d / "samples/00000001.png", std::ios::binary) << png;
  fs::remove(d / "samples/00000002.mask.png");
  fs::remove(d / "samples/00000003.json");
  const CliRun r = run_cli("dataset --verify " + shell_quoted(d));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("damaged samples/00000001.png: sha256 differs from the record"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("damaged samples/00000002.mask.png: missing"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("missing samples/00000003: no record"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 complete, 1 missing, 2 damaged"), std::string::npos) << r.out;
}

// Contract: bad input is an error naming the option, file or line, non-zero,
// and writes nothing (the heads load before the folder is made).
TEST(DatasetCommand, BadInputIsAClearError) {
  const fs::path d = cli_scratch("dataset_bad");
  fs::remove_all(d);
  const std::string out = " --out " + shell_quoted(d);
  CliRun r = run_cli("dataset --head builtin --count 2 --shard 3/2" + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--shard '3/2': expected I/N"), std::string::npos) << r.err;
  r = run_cli("dataset --head builtin --count 2 --camera three-quarter" + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--camera 'three-quarter'"), std::string::npos) << r.err;
  r = run_cli("dataset --head builtin --count 0" + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--count"), std::string::npos) << r.err;
  const fs::path heads = cli_scratch("bad_heads.txt");
  std::ofstream(heads) << "# heads\nbuiltin\nhead.obj furlongs\n";
  r = run_cli("dataset --heads " + shell_quoted(heads) + " --count 2" + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad_heads.txt:3: units 'furlongs': expected mm, cm or m"), std::string::npos) << r.err;
  r = run_cli("dataset --head no-such-head.obj --count 2" + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no-such-head.obj"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d)) << "no output for bad input";
  // A folder is one dataset: other options into it are refused, naming the field.
  const fs::path ref = cli_scratch("dataset_other_options");
  fs::remove_all(ref);
  fs::copy(reference(), ref, fs::copy_options::recursive);
  r = run_cli("dataset --head builtin --count 6 --size 64x48 --camera left-eye --seed 6 --out " + shell_quoted(ref));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("field 'seed'"), std::string::npos) << r.err;
}

// Contract (item 1, --sequence): a clip runs the behaviour engine: one frame
// record per frame at t = n / fps (with its image and mask), listed by the
// clip's record; over the clip the gaze moves (saccades, drift) and the
// behaviour engine's events are recorded.
TEST(DatasetCommand, SequenceWritesAFrameRecordPerFrame) {
  const fs::path d = cli_scratch("dataset_sequence");
  fs::remove_all(d);
  const CliRun r = run_cli("dataset --head builtin --count 1 --size 48x32 --camera eyes --sequence 2 --fps 10 --seed 3 --out " +
                           shell_quoted(d));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json clip = json::parse(slurp(d / "samples/00000000.json"));
  EXPECT_EQ(clip["kind"], "clip");
  ASSERT_EQ(clip["frames"].size(), 21u);
  EXPECT_EQ(clip["files"].size(), 21u * 3u);
  double lo = 1e9, hi = -1e9;
  std::string events;
  for (size_t n = 0; n < clip["frames"].size(); ++n) {
    const json f = json::parse(slurp(d / clip["frames"][n]["record"].get<std::string>()));
    EXPECT_EQ(f["frame"], n);
    EXPECT_NEAR(f["t_s"].get<double>(), 0.1 * double(n), 1e-9);
    EXPECT_TRUE(fs::exists(d / f["image"].get<std::string>()));
    const double yaw = f["eyes"]["left"]["gaze"]["yaw_head_deg"].get<double>();
    lo = std::min(lo, yaw), hi = std::max(hi, yaw);
    events += f["events"].get<std::string>() + " ";
  }
  EXPECT_GT(hi - lo, 1.0) << "the gaze should move over 2 s of idle behaviour";
  EXPECT_NE(events.find("saccade"), std::string::npos) << events;
  EXPECT_EQ(run_cli("dataset --verify " + shell_quoted(d)).exit_code, 0);
}

}  // namespace
}  // namespace palpebra::test
