// `palpebra calibrate`: solve the gaze -> contraction tables on a head.
#include <cstdio>
#include <filesystem>

#include "commands.hpp"
#include "calibration_options.hpp"
#include "head_source.hpp"
#include "palpebra/io/calibration_file.hpp"
#include "palpebra/lids/lid_method_traits.hpp"

namespace palpebra::cli {

namespace {
struct CalibrateOptions {
  HeadOptions head;
  std::string method = "all";
  std::string targets = "thesis";
  std::string out;
};

int fail(const std::string& m) {
  std::fprintf(stderr, "palpebra calibrate: error: %s\n", m.c_str());
  return 1;
}

void print_table(const char* lid, const ContractionTable& t) {
  std::printf("    %-5s (%s):", lid, t.unit.c_str());
  for (size_t i = 0; i < t.pitch_deg.size(); ++i) {
    std::printf(" %+.1f°→%.4g", t.pitch_deg[i], t.contraction[i]);
    if (i < t.residual_mm.size()) std::printf(" (%+.3f mm)", t.residual_mm[i]);
  }
  std::printf("\n");
}

int run_calibrate(const CalibrateOptions& o) {
  std::vector<LidMethod> methods;
  if (o.method == "all") {
    for (LidMethod m : lid_moving_methods()) methods.push_back(m);
  } else {
    auto m = lid_method_from_name(o.method);
    if (!m) return fail("--method '" + o.method + "': unknown method; expected all or one of " + lid_method_list());
    methods = {*m};
  }
  Result<CalibrationTargets> targets = load_targets(o.targets);
  if (!targets) return fail(targets.error().message);
  Result<Head> head = load_head(o.head);
  if (!head) return fail(head.error().message);
  Result<Calibration> c = calibrate(*head, methods, *targets);
  if (!c) return fail(c.error().message);
  std::printf("calibration of %s with targets '%s'\n", o.head.head.c_str(), c->targets_name.c_str());
  std::printf("  targets (pitch_deg: upper_mm, lower_mm):");
  for (const CalibrationRow& r : c->targets) std::printf(" %+.1f: %+.2f, %+.2f;", r.pitch_deg, r.upper_mm, r.lower_mm);
  std::printf("\n");
  for (const MethodCalibration& m : c->methods) {
    std::printf("%s\n", lid_method_name(m.method));
    for (Side s : {Side::left, Side::right}) {
      std::printf("  %s eye\n", side_name(s));
      print_table("upper", m.eyes[size_t(s)].upper);
      print_table("lower", m.eyes[size_t(s)].lower);
    }
  }
  if (!o.out.empty()) {
    if (Result<void> w = io::write_calibration_json(o.out, *c); !w) return fail(w.error().message);
    std::fprintf(stderr, "palpebra calibrate: wrote %s\n", o.out.c_str());
  }
  return 0;
}
}  // namespace

void add_calibrate_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* sub = app.add_subcommand("calibrate", "Solve each lid muscle's gaze -> contraction table (thesis eqs. 3.8-3.10)");
  add_head_options(*sub, o->head);
  sub->add_option("--method", o->method, "method to calibrate, or 'all'")->capture_default_str();
  sub->add_option("--targets", o->targets, "lid targets: thesis, physiological or FILE.csv (pitch_deg,upper_mm,lower_mm)")
      ->capture_default_str();
  sub->add_option("--out", o->out, "write the tables as JSON (use with --calibration elsewhere)");
  sub->callback([o, &run] { run = [o] { return run_calibrate(*o); }; });
}

}  // namespace palpebra::cli
