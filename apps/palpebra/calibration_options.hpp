// --calibration and --targets, shared by the commands that pose lids.
#pragma once

#include <string>

#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

namespace palpebra::cli {

// --method NAME: the lid method, or "--method 'x': unknown method; expected one
// of ..." (the methods' names from lid_method_traits.hpp).
Result<LidMethod> method_option(const std::string& name);
// Its help text: "lid method: eyeball-only, waters-linear, ...".
std::string method_option_help();

// "thesis", "physiological" or a CSV file of pitch_deg,upper_mm,lower_mm rows.
Result<CalibrationTargets> load_targets(const std::string& spec);

// Builds the engine for `method`: with the tables of a calibration file when
// `calibration_file` is set, else calibrated on the fly with `targets`
// ("thesis" by default).
Result<EyelidEngine> make_engine(const Head& head, LidMethod method, const std::string& calibration_file,
                                 const std::string& targets = "thesis");

}  // namespace palpebra::cli
