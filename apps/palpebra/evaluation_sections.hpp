// `palpebra evaluate`: the report's sections, each measured into JSON (the
// report's contract) plus the series its plots draw. The measurement itself is
// in the core library (include/palpebra/evaluation); this layer chooses the
// heads, grids and references, and names things for the report.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "palpebra/error.hpp"
#include "palpebra/evaluation/lid_sweep.hpp"
#include "palpebra/evaluation/penetration_grid.hpp"
#include "palpebra/evaluation/saccade_measurement.hpp"
#include "palpebra/io/gltf.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

namespace palpebra::cli {

// The methods in report order.
const std::vector<LidMethod>& evaluated_methods();

// Built-in head engines calibrated with the thesis targets, one per method.
struct BuiltinSetup {
  std::unique_ptr<Head> head;         // on the heap: the engines point at it
  std::vector<EyelidEngine> engines;  // evaluated_methods() order
  const EyelidEngine& engine(LidMethod m) const;
};
Result<BuiltinSetup> make_builtin_setup();

// Progress: called with a short label after each unit of work.
using Tick = std::function<void(const std::string&)>;

// 1. Table 4.2 on the built-in head.
nlohmann::json table_4_2_section(const BuiltinSetup& s);

// 3. The ICT-FaceKit comparison on `kit`: the neutral head and its eye shapes
// (the shipped scanned head's morph targets, or the kit's OBJs), read from
// `source` (a path, for the report).
size_t scan_section_steps();
// The kit's geometry pieces (vertex index ranges from its README), for the
// per-part breakdown of an error over a region: {"face": {vertices, rms_mm,
// max_mm}, "eyelashes": ..., "eye_socket_and_tear_meshes": ...}.
nlohmann::json ict_parts_error(const std::vector<uint32_t>& region, const std::vector<double>& distances_mm);
Result<nlohmann::json> scan_section(const io::MeshWithTargets& kit, const std::string& source, const Tick& tick);

// 4. Physiology: the series for its plots.
struct PhysiologyData {
  std::vector<double> pitches;
  std::map<std::string, std::vector<EyeMeasurement>> sweep;  // label -> one per pitch
  std::vector<std::string> sweep_order;
  std::vector<BlinkTraceSample> blink;
  BlinkPhases blink_phases;
  std::vector<MeasuredSaccade> saccades;
};
nlohmann::json physiology_section(const BuiltinSetup& s, PhysiologyData& data, const Tick& tick);

// 5. Penetration over yaw × pitch ±40° (5° steps) × blink {0, 0.5, 1}.
struct PenetrationData {
  std::map<std::string, PenetrationGrid> grids;
  std::string worst;  // the method with the deepest penetration
};
nlohmann::json penetration_section(const BuiltinSetup& s, PenetrationData& data, const Tick& tick);

}  // namespace palpebra::cli
