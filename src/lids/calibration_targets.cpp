// Calibration target sets: the thesis's Table 4.2, a physiological curve, and
// validated caller rows.
#include <cmath>
#include <sstream>

#include "palpebra/lids/calibration.hpp"

namespace palpebra {

CalibrationTargets thesis_targets() {
  // Table 4.2, first column (the person): upper +1.8 / −2.9 mm, lower +1.2 / −1.5 mm at ±15°.
  return {"thesis", {{-15, -2.9, -1.5}, {0, 0, 0}, {15, 1.8, 1.2}}};
}

// Derivation of the physiological curve (physiology.md):
//
// Upper lid. Becker & Fuchs 1988: in steady fixation the upper lid rotates about
// as much as the eye. The upper margin midpoint lies on an arc about the globe's
// centre of radius R_lid ≈ 12.5 mm (globe radius 12 mm plus the cornea's bulge
// under the margin) at height h0 = 4.5 mm above the eye's horizontal plane at
// primary gaze (the lid covers the top 1–2 mm of a 5.75 mm limbus radius), i.e.
// at elevation φ0 = asin(h0 / R_lid) ≈ 21.1°. Turning it with the eye by θ:
//
//   upper(θ) = R_lid · (sin(φ0 + θ) − sin φ0)
//
// (−3.2 mm at −15°, +2.9 mm at +15°, −8.5 mm at −40°).
//
// Lower lid, down-gaze. Read, Collins, Carney & Iskander 2006: the vertical
// aperture falls from 9.7 mm at primary gaze to 6.4 mm at 40° down, ≈ linearly
// (0.0825 mm/°). Aperture = upper − lower + 9.7, so the lower lid is chosen to
// give that aperture:
//
//   lower(θ) = upper(θ) + 9.7 − A(θ),   A(θ) = 9.7 + (9.7 − 6.4)/40 · θ   (θ ≤ 0)
//
// Lower lid, up-gaze (no aperture data in physiology.md): the thesis's person
// (Table 4.2) moves the lower lid 1.2 mm for the upper lid's 1.8 mm, so
// lower(θ) = (1.2/1.8) · upper(θ) for θ > 0.
CalibrationTargets physiological_targets() {
  constexpr double r_lid = 12.5, h0 = 4.5;
  const double phi0 = std::asin(h0 / r_lid);
  CalibrationTargets t{"physiological", {}};
  for (int deg = -40; deg <= 40; deg += 5) {
    const double th = deg_to_rad(deg);
    const double upper = r_lid * (std::sin(phi0 + th) - std::sin(phi0));
    double lower;
    if (deg <= 0) {
      const double aperture = 9.7 + (9.7 - 6.4) / 40.0 * deg;
      lower = upper + 9.7 - aperture;
    } else {
      lower = 1.2 / 1.8 * upper;
    }
    t.rows.push_back({double(deg), upper, lower});
  }
  return t;
}

Result<CalibrationTargets> targets_from_rows(std::string name, std::vector<CalibrationRow> rows) {
  if (rows.empty()) return Error{"calibration targets '" + name + "': no rows; expected at least one (pitch_deg, upper_mm, lower_mm)"};
  for (size_t i = 0; i < rows.size(); ++i) {
    const CalibrationRow& r = rows[i];
    auto bad = [&](const char* field, double v, const char* expected) {
      std::ostringstream m;
      m << "calibration targets '" << name << "', row " << i + 1 << ": " << field << " " << v << " is invalid; expected "
        << expected;
      return Error{m.str()};
    };
    if (!std::isfinite(r.pitch_deg)) return bad("pitch_deg", r.pitch_deg, "a finite angle in degrees");
    if (!std::isfinite(r.upper_mm)) return bad("upper_mm", r.upper_mm, "a finite displacement in mm");
    if (!std::isfinite(r.lower_mm)) return bad("lower_mm", r.lower_mm, "a finite displacement in mm");
    if (std::abs(r.pitch_deg) > 60) return bad("pitch_deg", r.pitch_deg, "an angle within ±60 degrees");
    if (std::abs(r.upper_mm) > 20) return bad("upper_mm", r.upper_mm, "a displacement within ±20 mm");
    if (std::abs(r.lower_mm) > 20) return bad("lower_mm", r.lower_mm, "a displacement within ±20 mm");
    if (i > 0 && !(r.pitch_deg > rows[i - 1].pitch_deg)) {
      std::ostringstream m;
      m << "calibration targets '" << name << "', row " << i + 1 << ": pitch_deg " << r.pitch_deg
        << " must be greater than row " << i << "'s " << rows[i - 1].pitch_deg << " (strictly increasing)";
      return Error{m.str()};
    }
  }
  return CalibrationTargets{std::move(name), std::move(rows)};
}

Result<CalibrationTargets> targets_by_name(std::string_view name) {
  if (name == "thesis") return thesis_targets();
  if (name == "physiological") return physiological_targets();
  return Error{"unknown calibration target set '" + std::string(name) + "'; expected thesis or physiological"};
}

const MethodCalibration* Calibration::find(LidMethod method) const {
  for (const MethodCalibration& m : methods)
    if (m.method == method) return &m;
  return nullptr;
}

Result<void> validate_calibration(const Calibration& c) {
  for (size_t i = 0; i < c.methods.size(); ++i) {
    const MethodCalibration& m = c.methods[i];
    for (size_t j = 0; j < i; ++j)
      if (c.methods[j].method == m.method)
        return Error{"methods[" + std::to_string(i) + "] (" + lid_method_name(m.method) + "): method appears twice"};
    for (Side s : {Side::left, Side::right}) {
      const EyeCalibration& e = m.eyes[static_cast<int>(s)];
      const std::pair<const char*, const ContractionTable*> tables[] = {{"upper", &e.upper}, {"lower", &e.lower}};
      for (const auto& [lid, t] : tables) {
        const Result<void> ok = validate_contraction_table(*t);
        if (!ok)
          return Error{"methods[" + std::to_string(i) + "] (" + lid_method_name(m.method) + ")." + side_name(s) + "." +
                       lid + ": " + ok.error().message};
      }
    }
  }
  return {};
}

}  // namespace palpebra
