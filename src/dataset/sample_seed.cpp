// Counter-based per-sample streams (sample_seed.hpp).
#include "palpebra/dataset/sample_seed.hpp"

namespace palpebra::dataset {

uint64_t sample_seed(uint64_t seed, uint64_t index) {
  // Two SplitMix64 rounds: the first scrambles the dataset seed, the second
  // mixes the index into it (a bijection of the index for a fixed seed).
  const uint64_t s = SplitMix64(seed).next();
  return SplitMix64(s ^ (index * 0xD1B54A32D192ED03ull)).next();
}

Pcg32 sample_stream(uint64_t seed, uint64_t index, SamplePurpose purpose) {
  return Pcg32(sample_seed(seed, index), static_cast<uint64_t>(purpose));
}

}  // namespace palpebra::dataset
