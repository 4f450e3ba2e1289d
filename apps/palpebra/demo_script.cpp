// The demo's script (demo_script.hpp).
#include "demo_script.hpp"

#include <cmath>

#include "palpebra/expressions/emotion.hpp"
#include "palpebra/geometry/vec.hpp"

namespace palpebra::cli {
namespace {

TargetEvent fixate(double t, const Vec3& p) {
  TargetEvent e;
  e.t_s = t;
  e.kind = TargetKind::fixate;
  e.point_mm = p;
  return e;
}

TargetEvent idle(double t, GazeMode mode) {
  TargetEvent e;
  e.t_s = t;
  e.kind = TargetKind::idle;
  e.mode = mode;
  return e;
}

}  // namespace

DemoScript demo_script(const Vec3& mid, double duration_s, double fps, uint64_t seed, double light_cd_m2) {
  DemoScript d;
  BehaviourSpec& s = d.spec;
  s.duration_s = duration_s;
  s.fps = fps;
  s.seed = seed;
  s.pupil.light_cd_m2 = light_cd_m2;
  s.mode = GazeMode::listening;
  auto at = [&](double x, double y, double z) { return Vec3(mid + Vec3(float(x), float(y), float(z))); };
  // 0-3 s: listening to a partner a metre ahead (idle gaze, blinks).
  d.segments.push_back({0.0, "listening"});
  s.timeline.push_back(idle(0, GazeMode::listening));
  // 3-7 s: a look around: large saccades up-left, down-right, up-right, down-left.
  d.segments.push_back({3.0, "looking around"});
  s.timeline.push_back(fixate(3.0, at(420, 300, 900)));
  s.timeline.push_back(fixate(4.0, at(-450, -380, 800)));
  s.timeline.push_back(fixate(5.0, at(-480, 260, 900)));
  s.timeline.push_back(fixate(6.0, at(430, -330, 800)));
  // 7-11.5 s: reading three lines on a page 35 cm away, 20 degrees down: five
  // fixations a line, about 250 ms each (Rayner 1998: 200-250 ms, saccades
  // of 7-9 characters), a return sweep to the next line's start. Near: the
  // eyes converge and the pupils constrict (near response).
  d.segments.push_back({7.0, "reading"});
  const double page = 350, down = std::tan(deg_to_rad(20.0)) * page;
  double t = 7.0;
  for (int line = 0; line < 3; ++line)
    for (int word = 0; word < 5; ++word, t += 0.28)
      s.timeline.push_back(fixate(t, at(-60 + 30 * word, -down - 12 * line, page)));
  // 11.5-12.5 s: still looking down at the page's end, a blink at downgaze
  // (the lids close from an already lowered upper lid).
  d.segments.push_back({11.5, "blink at downgaze"});
  s.timeline.push_back(fixate(11.5, at(0, -down - 30, page)));
  s.blink_times_s.push_back(11.9);
  // 12.5-15.5 s: back to the partner, surprised (AU1+2+5+26 preset) at 13 s.
  d.segments.push_back({12.5, "surprise"});
  s.timeline.push_back(fixate(12.5, at(0, 0, 1000)));
  if (Result<Expression> surprise = emotion_expression(Emotion::surprise, 1.0)) {
    ExpressionEvent e;
    e.t_s = 13.0;
    e.peak = *surprise;
    e.onset_s = 0.15;
    e.hold_s = 1.4;
    e.offset_s = 0.8;
    s.expressions.push_back(e);
  }
  // 15.5 s on: thinking (the idle model's gaze aversion, up and away).
  d.segments.push_back({15.5, "thinking"});
  s.timeline.push_back(idle(15.5, GazeMode::thinking));
  // A shorter clip keeps only the events within it.
  std::erase_if(s.timeline, [&](const TargetEvent& e) { return e.t_s > duration_s; });
  std::erase_if(s.expressions, [&](const ExpressionEvent& e) { return e.t_s > duration_s; });
  std::erase_if(s.blink_times_s, [&](double b) { return b > duration_s; });
  std::erase_if(d.segments, [&](const DemoSegment& g) { return g.t_s > duration_s; });
  return d;
}

const std::string& demo_mode_at(const DemoScript& script, double t_s) {
  size_t k = 0;
  for (size_t i = 0; i < script.segments.size(); ++i)
    if (script.segments[i].t_s <= t_s + 1e-9) k = i;
  return script.segments[k].mode;
}

}  // namespace palpebra::cli
