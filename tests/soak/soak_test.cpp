// Soak: one hour of behaviour at 60 frames/s (216,000 frames) on the built-in
// head, posed by the palpebra method into one reused Mesh buffer, as a host
// program that runs for hours would. Random gaze (seeded fixations on random
// points mixed with the idle gaze model), spontaneous, scripted and
// gaze-evoked blinks, lid saccades, micro-movements and random expressions. Contracts afterwards:
//  - the engine keeps no state: primary gaze with no blink, posed into the
//    buffer that took 216,000 frames, gives the rest lids within 0.01 mm (of a
//    fresh primary-gaze pose, and of the head's rest mesh);
//  - resident memory (/proc/self/statm) stays flat after warm-up, within 1 MB;
//  - the same seed gives the same final state bit for bit (a second behaviour
//    engine runs in lockstep and the final pose is repeated into a fresh mesh).
// Under AddressSanitizer (the asan preset, ~5x slower), or in the short form
// (PALPEBRA_TEST_SHORT=1, tests/short_mode.hpp), the same test simulates
// 3 minutes (10,800 frames) with the same contracts.
// Frame timing (no frame over 10x the median) is measured by `palpebra bench`
// (soak_jitter), not here: a timed test would fail on a loaded machine.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "palpebra/behaviour/behaviour_engine.hpp"
#include "palpebra/behaviour/random.hpp"
#include "palpebra/expressions/emotion.hpp"
#include "palpebra/geometry/vec.hpp"
#include "palpebra/head/builtin_head.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "short_mode.hpp"

namespace palpebra {
namespace {

// 1 hour at 60 fps; 3 minutes under ASan or in the short form (short_mode.hpp).
#if defined(__SANITIZE_ADDRESS__)
const long long kFrames = 3 * 60 * 60;
#else
const long long kFrames = test::short_mode() ? 3 * 60 * 60 : 60 * 60 * 60;
#endif
constexpr double kFps = 60;
constexpr long long kWarmUpFrames = 1800;  // 30 s: every code path has run and allocated once

// Resident set size in bytes (/proc/self/statm, second field, in pages).
size_t resident_bytes() {
  std::ifstream in("/proc/self/statm");
  size_t size = 0, resident = 0;
  in >> size >> resident;
  return resident * static_cast<size_t>(::sysconf(_SC_PAGESIZE));
}

// Random gaze for a whole session: a fixation on a random point (yaw ±35°,
// pitch -35..+28° from the eyes, 0.3-3 m away) every 1.5-6 s, and every third
// event a return to the idle model in a random mode.
BehaviourSpec soak_spec(const Head& head, uint64_t seed, double duration_s) {
  BehaviourSpec s;
  s.duration_s = duration_s;
  s.fps = kFps;
  s.seed = seed;
  s.mode = GazeMode::talking;
  s.blink_times_s = {2.0, 2.4, duration_s / 2};
  const auto eyes = head.rig.eyeballs();
  const Vec3 cyclops = 0.5f * (eyes[0].centre + eyes[1].centre);
  Pcg32 rng(seed, 77);
  const GazeMode modes[] = {GazeMode::listening, GazeMode::talking, GazeMode::thinking};
  int n = 0;
  for (double t = 1.0; t < duration_s; t += rng.uniform(1.5, 6.0), ++n) {
    TargetEvent e;
    e.t_s = t;
    if (n % 3 == 2) {
      e.kind = TargetKind::idle;
      e.mode = modes[rng.next_u32() % 3];
    } else {
      const double yaw = deg_to_rad(rng.uniform(-35, 35)), pitch = deg_to_rad(rng.uniform(-35, 28));
      const double d = rng.uniform(300, 3000);
      // +X is the head's left, +Y up, the face looks along +Z.
      e.point_mm = cyclops + Vec3(float(d * std::cos(pitch) * std::sin(yaw)), float(d * std::sin(pitch)),
                                  float(d * std::cos(pitch) * std::cos(yaw)));
    }
    s.timeline.push_back(e);
  }
  // Random expressions (docs/expressions.md): an emotion or a one-sided action
  // unit every few seconds, held a while and released, so the frames cover the
  // expression stage and its composition with gaze and blinks.
  const Emotion emotions[] = {Emotion::surprise, Emotion::fear,      Emotion::anger,
                              Emotion::sadness,  Emotion::happiness, Emotion::disgust};
  const ActionUnit units[] = {ActionUnit::au1, ActionUnit::au2, ActionUnit::au4, ActionUnit::au5,
                              ActionUnit::au6, ActionUnit::au7, ActionUnit::au9, ActionUnit::au46};
  for (double t = 3.0; t < duration_s - 10; t += rng.uniform(4.0, 12.0)) {
    ExpressionEvent x;
    x.t_s = t;
    x.onset_s = rng.uniform(0.1, 0.8);
    x.hold_s = rng.uniform(0.5, 3.0);
    x.offset_s = rng.uniform(0.2, 1.5);
    if (rng.next_u32() % 2 == 0) {
      x.peak = *emotion_expression(emotions[rng.next_u32() % 6], rng.uniform(0.2, 1.0));
    } else {
      x.peak.at(units[rng.next_u32() % 8], rng.next_u32() % 2 ? Side::left : Side::right) = rng.uniform(0.2, 1.0);
    }
    s.expressions.push_back(x);
  }
  return s;
}

// FNV-1a over the bytes of a frame's numbers: bit-for-bit equality of streams.
void hash_bytes(uint64_t& h, const void* p, size_t n) {
  const unsigned char* b = static_cast<const unsigned char*>(p);
  for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
}
void hash_frame(uint64_t& h, const FrameState& f) {
  for (int e = 0; e < 2; ++e) {
    hash_bytes(h, &f.gaze.eye[size_t(e)].yaw_deg, sizeof(double));
    hash_bytes(h, &f.gaze.eye[size_t(e)].pitch_deg, sizeof(double));
    hash_bytes(h, &f.blink[size_t(e)], sizeof(double));
    hash_bytes(h, f.lid_pitch_deg.value()[size_t(e)].data(), 2 * sizeof(double));
  }
  hash_bytes(h, &f.events, sizeof f.events);
  for (const auto& au : f.expression.intensity) hash_bytes(h, au.data(), au.size() * sizeof(double));
}

double max_lid_difference_mm(const Mesh& a, const Mesh& b, const std::vector<uint32_t>& vertices) {
  double worst = 0;
  for (uint32_t v : vertices) worst = std::max(worst, double((a.positions[v] - b.positions[v]).norm()));
  return worst;
}

// Contract (issue #10 soak): after an hour of random gaze, blinks and expressions into one
// reused buffer, primary gaze without blink gives the rest lids within 0.01 mm
// (both a fresh primary-gaze pose and the head's rest mesh);
// memory stays flat within 1 MB after warm-up; the same seed gives the same
// final state bit for bit.
TEST(Soak, AnHourOfBehaviourLeavesNoDriftNoGrowthAndIsDeterministic) {
  const Head head = make_builtin_head();
  Result<EyelidEngine> engine = EyelidEngine::create(head, LidMethod::palpebra);
  ASSERT_TRUE(engine.ok()) << engine.error().message;
  const uint64_t seed = 20261214;
  const BehaviourSpec spec = soak_spec(head, seed, double(kFrames - 1) / kFps);
  Result<BehaviourEngine> behaviour = BehaviourEngine::create(spec, head.rig.eyeballs());
  Result<BehaviourEngine> twin = BehaviourEngine::create(spec, head.rig.eyeballs());
  ASSERT_TRUE(behaviour.ok()) << behaviour.error().message;
  ASSERT_TRUE(twin.ok());

  // The rest lids: primary gaze, open, posed into a fresh copy of the rest mesh.
  Mesh rest = head.mesh;
  engine->pose(LidState{}, rest);

  Mesh buffer = head.mesh;  // the one buffer every frame is posed into
  uint64_t hash = 14695981039346656037ull, twin_hash = hash;
  size_t rss_after_warm_up = 0, rss_max = 0, rss_min = SIZE_MAX;
  long long frames = 0, blinks = 0, saccades = 0, invalid = 0, expressive = 0;
  double max_blink = 0, min_pitch = 0, max_pitch = 0, max_abs_yaw = 0;
  FrameState last;
  while (!behaviour->done()) {
    const FrameState f = behaviour->step();
    hash_frame(hash, f);
    hash_frame(twin_hash, twin->step());
    // The eyelid engine's input for this frame, expression included.
    LidState state = f;
    if (!validate_lid_state(state)) {
      ++invalid;
      continue;
    }
    engine->pose(state, buffer);
    blinks += (f.events & kEventBlink) != 0;
    saccades += (f.events & kEventSaccade) != 0;
    max_blink = std::max(max_blink, f.blink[0]);
    min_pitch = std::min(min_pitch, f.gaze.eye[0].pitch_deg);
    max_pitch = std::max(max_pitch, f.gaze.eye[0].pitch_deg);
    max_abs_yaw = std::max(max_abs_yaw, std::abs(f.gaze.eye[0].yaw_deg));
    expressive += !f.expression.is_zero();
    last = f;
    if (++frames == kWarmUpFrames) rss_after_warm_up = resident_bytes();
    if (frames > kWarmUpFrames && frames % 600 == 0) {
      const size_t rss = resident_bytes();
      rss_max = std::max(rss_max, rss);
      rss_min = std::min(rss_min, rss);
    }
  }
  const size_t rss_end = resident_bytes();
  rss_max = std::max(rss_max, rss_end);
  rss_min = std::min({rss_min, rss_end, rss_after_warm_up});

  // The session really was a session: every frame, random gaze over the range, blinks.
  EXPECT_EQ(frames, kFrames);
  EXPECT_EQ(invalid, 0);
  EXPECT_GE(blinks, kFrames / 60 / 60 * 8) << "at least 8 blinks a minute";
  EXPECT_GE(saccades, kFrames / 60 / 10) << "at least one saccade every 10 s";
  EXPECT_GT(max_blink, 0.99);
  EXPECT_LT(min_pitch, -20);
  EXPECT_GT(max_pitch, 15);
  EXPECT_GT(max_abs_yaw, 25);
  EXPECT_GT(expressive, kFrames / 10) << "frames with an expression";

  // No drift: primary gaze, no blink, into the reused buffer = the rest lids.
  Mesh final_pose = buffer;
  engine->pose(LidState{}, buffer);
  const double drift = max_lid_difference_mm(buffer, rest, engine->touched_vertices());
  EXPECT_LE(drift, 0.01) << "mm between the lids after the soak and a fresh primary-gaze pose";
  const double from_rest_mesh = max_lid_difference_mm(buffer, head.mesh, engine->touched_vertices());
  EXPECT_LE(from_rest_mesh, 0.01) << "mm between the lids after the soak and the head's rest mesh";

  // Flat memory after warm-up.
  const double growth_mb = (double(rss_max) - double(rss_min)) / (1024.0 * 1024.0);
  EXPECT_LE(growth_mb, 1.0) << "resident memory after warm-up: " << rss_after_warm_up << " .. " << rss_max << " bytes";

  // Determinism: the twin engine (same spec and seed) gave the same frames bit
  // for bit, and the last frame posed into a fresh mesh matches the buffer's.
  EXPECT_EQ(hash, twin_hash);
  Mesh fresh = head.mesh;
  engine->pose(last, fresh);
  EXPECT_EQ(std::memcmp(fresh.positions.data(), final_pose.positions.data(), fresh.positions.size() * sizeof(Vec3)), 0)
      << "the final frame posed into a fresh mesh differs from the reused buffer";
  std::printf("soak: %lld frames (%.0f s of behaviour), %lld blinks, %lld saccades, lid drift %.2g mm "
              "(%.2g mm from the rest mesh), "
              "resident %.1f MB (+%.3f MB after warm-up), final state hash %016llx\n",
              frames, double(frames) / kFps, blinks, saccades, drift, from_rest_mesh,
              double(rss_after_warm_up) / (1024.0 * 1024.0),
              growth_mb, static_cast<unsigned long long>(hash));
}

}  // namespace
}  // namespace palpebra
