// libFuzzer target: calibration JSON (palpebra/io/calibration_file.hpp
// parse_calibration_json); a table that loads must also be usable: every
// contraction lookup across the pitch range is finite.
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "palpebra/io/calibration_file.hpp"

PALPEBRA_FUZZ_TARGET(calibration_json) {
  using namespace palpebra;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Result<Calibration> r = io::parse_calibration_json(text, "fuzz.json", fuzz::limits());
  if (fuzz::failed_properly(r, "fuzz.json")) return false;
  if (r->methods.empty()) fuzz::broken("a calibration without methods loaded");
  for (const MethodCalibration& m : r->methods)
    for (const EyeCalibration& e : m.eyes)
      for (const ContractionTable* t : {&e.upper, &e.lower})
        for (double pitch = -60; pitch <= 60; pitch += 7.5)
          if (!std::isfinite(contraction_at(*t, pitch))) fuzz::broken("a loaded table gives a non-finite contraction");
  return true;
}
