// palpebra/evaluation/scan_fit.hpp: fitting a lid method to a scanned lid shape.
//
// A scan's expression shape (ICT-FaceKit eyeLookUp, eyeLookDown, eyeBlink) moves
// the lids of a real face but gives neither the gaze angle nor a rotation of the
// eyes. Each method is fitted to it the way the thesis fits a person (thesis
// eqs. 3.8-3.10): by calibration on the lid margin midpoints.
//
// Gaze shapes. For a candidate vertical gaze θ the method is calibrated with the
// targets {(0°, 0, 0), (θ, upper_scan, lower_scan)}, so that at θ its upper and
// lower margin midpoints land exactly on the scan's (calibrate(), ±0.05 mm);
// the shape's eye is posed at θ (the other eye at 0°) and compared with the scan
// per vertex over the region. θ is chosen to minimise the RMS error: a grid over
// [gaze_min_deg, gaze_max_deg], then golden-section search in the best grid
// cell. A method whose fitted lids do not depend on θ (the linear muscle
// methods: their lids move by k·field whatever the eye's rotation) has a flat
// error curve; then θ is undetermined by the scan and the person-scaled angle
// is reported instead (the angle at which the person's calibration targets,
// linearly interpolated and extrapolated, give the scan's upper-lid displacement).
// Where the curve has a plateau at its minimum (every θ within flat_rms_mm of
// the least RMS), θ is the plateau's point nearest the person-scaled angle.
// The RMS at the person-scaled angle is reported for every method as well.
//
// Blink shapes. At gaze 0 the closure w in [0, 1] whose upper margin midpoint
// matches the scan's is found by bisection (the closure path is monotone); the
// error is taken there. For reference, the closure of least RMS error is
// found too (golden section).
//
// Horizontal gaze shapes (eyeLookIn, eyeLookOut). The thesis calibration is
// kept (it gives k = 0 at pitch 0), the shape's eye is posed at (yaw, 0), and
// the yaw of least RMS error is found: a 2.5° grid over [yaw_min, yaw_max],
// then golden-section search in the best grid cell. A method whose lids do not
// follow the yaw has a flat curve (gaze_from_error false; θ is then the grid's
// first point of least error, and says nothing).
//
// Action-unit shapes (eyeSquint: AU7, eyeWide: AU5). At gaze 0 the intensity
// in [0, 1] of that action unit on the shape's eye, of least RMS error (golden
// section, and the ends).
//
// The eyeball-only baseline does not move the lids, so its error is the shape
// itself: scan_baseline().
#pragma once

#include <array>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/evaluation/vertex_error.hpp"
#include "palpebra/expressions/action_unit.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/lids/calibration.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_method.hpp"

namespace palpebra {

// Vertical displacement (mm, + up) of one eye's upper and lower margin
// midpoints on the visible edge from `rest` to `shape` (visible_margin_midpoint,
// as measure_eye measures).
struct MarginDisplacement {
  double upper_mm = 0;
  double lower_mm = 0;
};
MarginDisplacement margin_displacement(const Mesh& rest, const Mesh& shape, const EyeRig& eye);

// The gaze angle (deg) at which `targets`' upper-lid column, linearly
// interpolated and extrapolated by its end segments (thesis eq. 3.10), reaches
// `upper_mm`. Errors when the column is flat over the needed range.
Result<double> person_scaled_gaze(const CalibrationTargets& targets, double upper_mm);

struct ScanFitOptions {
  double gaze_min_deg = 5;     // search range for θ
  double gaze_max_deg = 40;
  double grid_step_deg = 2.5;
  double tolerance_deg = 0.05; // golden-section stop
  double flat_rms_mm = 0.002;  // an RMS curve varying less than this is flat (θ undetermined)
  CalibrationTargets person = thesis_targets();  // for the person-scaled θ
};

struct ScanFit {
  LidMethod method = LidMethod::palpebra;
  Side eye = Side::left;
  double gaze_deg = 0;            // the vertical gaze found (0 for blink shapes)
  bool gaze_from_error = false;   // true: θ minimises the error; false: error flat in θ, θ person-scaled
  double blink = 0;               // the closure found (blink shapes)
  double intensity = 0;           // the action unit's intensity found (action-unit shapes)
  // Blink shapes, for reference: the closure that minimises the RMS error
  // (golden section on [0, 1]) and that RMS; the fit itself is the midpoint match.
  double blink_min_rms = 0;
  double rms_at_blink_min_rms_mm = 0;
  MarginDisplacement scan;        // the scan's midpoint displacements
  MarginDisplacement method_lids; // the method's, at the fit
  VertexError error;              // over the region, at the fit
  std::vector<double> distances_mm;  // per region vertex (region order), at the fit
  double rms_spread_mm = 0;       // max − min RMS over the θ grid
  double person_scaled_gaze_deg = 0;      // the person-scaled θ (gaze shapes)
  double rms_at_person_scaled_gaze_mm = 0;  // the RMS there: a comparison at one gaze for every method
  std::vector<std::array<double, 2>> rms_curve;  // (θ, RMS) at every evaluated θ, sorted by θ
  Calibration calibration;        // the calibration at the fit (gaze shapes)
};

// Fits `method` (not eyeball-only) to gaze shape `scan` of `eye` (see above).
// `head` is the rigged neutral; `scan` has its topology. Errors name the
// calibration that fails.
Result<ScanFit> fit_scan_gaze(const Head& head, LidMethod method, Side eye, const Mesh& scan,
                              const std::vector<uint32_t>& region, const ScanFitOptions& options = {});

// Fits the closure of `engine`'s method to blink shape `scan` of `eye` at gaze 0.
ScanFit fit_scan_blink(const EyelidEngine& engine, Side eye, const Mesh& scan, const std::vector<uint32_t>& region);

// Fits the yaw of `engine`'s pose to horizontal gaze shape `scan` of `eye`.
ScanFit fit_scan_yaw(const EyelidEngine& engine, Side eye, const Mesh& scan, const std::vector<uint32_t>& region,
                     double yaw_min_deg, double yaw_max_deg);

// Fits the intensity of `au` on `eye` (gaze 0) to action-unit shape `scan`.
ScanFit fit_scan_action_unit(const EyelidEngine& engine, Side eye, ActionUnit au, const Mesh& scan,
                             const std::vector<uint32_t>& region);

// The eyeball-only baseline: the lids at rest against the scan.
ScanFit scan_baseline(const Head& head, Side eye, const Mesh& scan, const std::vector<uint32_t>& region);

}  // namespace palpebra
