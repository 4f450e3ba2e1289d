// palpebra/dataset/sample_seed.hpp: a random stream per (seed, sample index, purpose).
//
// Counter-based: a sample's draws depend only on the dataset seed, the sample's
// index and what is drawn (the purpose), never on which shard or process draws
// it, nor on the samples drawn before. The 64-bit stream seed is SplitMix64
// (Steele, Lea & Flood 2014) of seed and index combined, so neighbouring
// indices get unrelated streams; each purpose is one of PCG32's independent
// sequences (random.hpp), so adding a draw to one purpose never shifts another.
#pragma once

#include <cstdint>

#include "palpebra/behaviour/random.hpp"

namespace palpebra::dataset {

// What a stream is drawn for (the PCG32 sequence number).
enum class SamplePurpose : uint64_t {
  head = 1,
  gaze = 2,
  camera = 3,
  lighting = 4,
  appearance = 5,  // iris colour, skin tone, pupil
  lids = 6,        // blink level, action units
  behaviour = 7,   // the behaviour engine's seed (--sequence)
};

// The 64-bit seed of sample `index` of a dataset seeded `seed`.
uint64_t sample_seed(uint64_t seed, uint64_t index);

// The stream for one purpose of one sample.
Pcg32 sample_stream(uint64_t seed, uint64_t index, SamplePurpose purpose);

}  // namespace palpebra::dataset
