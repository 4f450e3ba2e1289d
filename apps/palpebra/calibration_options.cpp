#include "calibration_options.hpp"

#include <filesystem>

#include "palpebra/io/calibration_file.hpp"
#include "palpebra/lids/lid_method_traits.hpp"

namespace palpebra::cli {

Result<LidMethod> method_option(const std::string& name) {
  Result<LidMethod> m = lid_method_from_name(name);
  if (!m) return Error{"--method '" + name + "': unknown method; expected one of " + lid_method_list()};
  return m;
}

std::string method_option_help() { return "lid method: " + lid_method_list(); }

Result<CalibrationTargets> load_targets(const std::string& spec) {
  if (spec == "thesis" || spec == "physiological") return targets_by_name(spec);
  if (std::filesystem::path(spec).extension() == ".csv") return io::read_calibration_targets_csv(spec);
  return Error{"--targets '" + spec + "': expected thesis, physiological or a .csv file of pitch_deg,upper_mm,lower_mm rows"};
}

Result<EyelidEngine> make_engine(const Head& head, LidMethod method, const std::string& calibration_file,
                                 const std::string& targets) {
  if (!lid_method_traits(method).moves_lids()) return EyelidEngine::create(head, method, Calibration{});
  if (!calibration_file.empty()) {
    Result<Calibration> c = io::read_calibration_json(calibration_file);
    if (!c) return c.error();
    if (!c->find(method))
      return Error{calibration_file + ": no tables for method '" + lid_method_name(method) +
                   "': run `palpebra calibrate --method " + lid_method_name(method) + " --out FILE`"};
    return EyelidEngine::create(head, method, *c);
  }
  Result<CalibrationTargets> t = load_targets(targets);
  if (!t) return t.error();
  Result<Calibration> c = calibrate(head, method, *t);
  if (!c) return c.error();
  return EyelidEngine::create(head, method, *c);
}

}  // namespace palpebra::cli
