// libFuzzer target: calibration targets CSV (palpebra/io/calibration_file.hpp
// parse_calibration_targets_csv).
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "palpebra/io/calibration_file.hpp"

PALPEBRA_FUZZ_TARGET(calibration_csv) {
  using namespace palpebra;
  std::string text(reinterpret_cast<const char*>(data), size);
  Result<CalibrationTargets> r = io::parse_calibration_targets_csv("fuzz.csv", std::move(text), fuzz::limits());
  return !fuzz::failed_properly(r, "fuzz.csv");
}
