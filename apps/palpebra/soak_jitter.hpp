// `palpebra bench`'s soak/jitter case: frame-time spread over a long session.
//
// A behaviour session (idle gaze, blinks, lid saccades; seeded) drives the
// palpebra method on one head, posed into one reused mesh as a host program
// would, and every frame (behaviour step + pose) is timed on its own. The
// contract of issue #10 is max <= 10x median: no frame hitches. It is measured
// here, not in a test, because a shared machine's preemptions show up as
// outliers. Each frame is timed twice: wall time (what a host sees, preemptions
// included) and the thread's CPU time (what the frame's own work costs: an
// allocation, a page fault or a slow path shows there, another process's turn
// on the core does not). The target is checked on CPU time; both are reported,
// with p99.
#pragma once

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

namespace palpebra::cli {

struct FrameTimes {
  double median_ns = 0, p99_ns = 0, max_ns = 0;
  double max_over_median() const { return median_ns > 0 ? max_ns / median_ns : 0; }
};

struct SoakJitter {
  long long frames = 0;
  FrameTimes wall, cpu;  // steady_clock; CLOCK_THREAD_CPUTIME_ID
};

// Times `frames` frames of behaviour + pose (seed `seed`, 60 fps) on `head`.
Result<SoakJitter> measure_soak_jitter(const Head& head, const EyelidEngine& engine, long long frames, uint64_t seed);

}  // namespace palpebra::cli
