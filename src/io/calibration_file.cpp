// Calibration JSON and target CSV.
#include "palpebra/io/calibration_file.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "csv_table.hpp"
#include "nesting_depth.hpp"
#include "palpebra/io/atomic_file.hpp"
#include "read_file.hpp"

namespace palpebra::io {

using nlohmann::json;

namespace {

json table_json(const ContractionTable& t) {
  return {{"unit", t.unit},           {"k_min", t.k_min},
          {"k_max", t.k_max},         {"pitch_deg", t.pitch_deg},
          {"contraction", t.contraction}, {"residual_mm", t.residual_mm}};
}

std::vector<double> numbers(const json& j, const std::string& field) {
  if (!j.is_array()) throw Failure(field + ": expected an array of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) throw Failure(field + "[" + std::to_string(i) + "]: expected a number");
    const double v = j[i].get<double>();
    if (!std::isfinite(v)) throw Failure(field + "[" + std::to_string(i) + "]: expected a finite number");
    out.push_back(v);
  }
  return out;
}

double number(const json& j, const char* key, const std::string& field) {
  if (!j.contains(key) || !j[key].is_number()) throw Failure(field + "." + key + ": expected a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) throw Failure(field + "." + key + ": expected a finite number");
  return v;
}

// Bounds that keep eq. 3.10's interpolation and extrapolation finite: angles
// are eye rotations, contractions are muscle units (mm for the methods
// palpebra calibrates, tens at most), rows are distinct angles.
constexpr double kMaxContraction = 1000, kMinPitchStepDeg = 1e-6;
std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
void check_table_bounds(const ContractionTable& t, const std::string& field) {
  for (double k : {t.k_min, t.k_max})
    if (std::abs(k) > kMaxContraction)
      throw Failure(field + ": k_min and k_max: expected numbers within ±" + std::to_string(int(kMaxContraction)) +
                    ", got " + g(k));
  for (size_t i = 0; i < t.pitch_deg.size(); ++i) {
    // Built by appending: GCC 12 warns a false -Wrestrict on "[" + std::string&& (its PR 105651).
    std::string row = "[";
    row += std::to_string(i);
    row += ']';
    if (std::abs(t.pitch_deg[i]) > 90)
      throw Failure(field + ".pitch_deg" + row + ": expected an eye angle within ±90°, got " + std::to_string(t.pitch_deg[i]));
    if (i < t.contraction.size() && std::abs(t.contraction[i]) > kMaxContraction)
      throw Failure(field + ".contraction" + row + ": expected a contraction within ±" +
                    std::to_string(int(kMaxContraction)) + ", got " + g(t.contraction[i]));
    if (i > 0 && t.pitch_deg[i] - t.pitch_deg[i - 1] < kMinPitchStepDeg)
      throw Failure(field + ".pitch_deg" + row + ": expected angles increasing by at least 1e-6° from row to row");
  }
}

ContractionTable table_from(const json& j, const std::string& field) {
  if (!j.is_object()) throw Failure(field + ": expected a table object");
  ContractionTable t;
  t.unit = j.value("unit", "");
  t.k_min = number(j, "k_min", field);
  t.k_max = number(j, "k_max", field);
  t.pitch_deg = numbers(j.value("pitch_deg", json()), field + ".pitch_deg");
  t.contraction = numbers(j.value("contraction", json()), field + ".contraction");
  if (j.contains("residual_mm")) t.residual_mm = numbers(j["residual_mm"], field + ".residual_mm");
  if (const Result<void> ok = validate_contraction_table(t); !ok) throw Failure(field + ": " + ok.error().message);
  check_table_bounds(t, field);
  return t;
}

}  // namespace

Result<void> write_calibration_json(const std::filesystem::path& path, const Calibration& c) {
  json j;
  j["format"] = "palpebra-calibration";
  j["version"] = 1;
  j["targets"]["name"] = c.targets_name;
  j["targets"]["rows"] = json::array();
  for (const CalibrationRow& r : c.targets) j["targets"]["rows"].push_back({r.pitch_deg, r.upper_mm, r.lower_mm});
  j["methods"] = json::array();
  for (const MethodCalibration& m : c.methods) {
    json jm;
    jm["method"] = lid_method_name(m.method);
    for (Side s : {Side::left, Side::right}) {
      const EyeCalibration& e = m.eyes[size_t(s)];
      jm[side_name(s)] = {{"upper", table_json(e.upper)}, {"lower", table_json(e.lower)}};
    }
    j["methods"].push_back(jm);
  }
  return write_bytes_atomically(path, j.dump(1) + "\n");
}

Result<Calibration> read_calibration_json(const std::filesystem::path& path, const LoadLimits& limits) {
  Result<std::string> text = detail::read_file_bytes(path, limits.max_file_bytes);
  if (!text) return text.error();
  return parse_calibration_json(*text, path.string(), limits);
}

Result<Calibration> parse_calibration_json(std::string_view text, const std::string& name, const LoadLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    return Error{name + ": " + over_limit("the text has " + std::to_string(text.size()) + " bytes", "file_bytes",
                                          limits.max_file_bytes)};
  if (auto r = detail::check_nesting_depth(text, name, limits.max_nesting_depth); !r) return r.error();
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded()) return Error{name + ": not valid JSON (expected a calibration from `palpebra calibrate --out`)"};
  try {
    if (!j.is_object() || j.value("format", "") != "palpebra-calibration")
      throw Failure("format: expected \"palpebra-calibration\"");
    if (!(j.value("version", json()) == 1)) throw Failure("version: expected 1");  // compared as JSON: no cast
    Calibration c;
    if (j.contains("targets")) {
      c.targets_name = j["targets"].value("name", "");
      const json& rows = j["targets"].value("rows", json::array());
      if (!rows.is_array()) throw Failure("targets.rows: expected an array");
      for (size_t i = 0; i < rows.size(); ++i) {
        const auto v = numbers(rows[i], "targets.rows[" + std::to_string(i) + "]");
        if (v.size() != 3) throw Failure("targets.rows[" + std::to_string(i) + "]: expected [pitch_deg, upper_mm, lower_mm]");
        c.targets.push_back({v[0], v[1], v[2]});
      }
    }
    const json& methods = j.value("methods", json());
    if (!methods.is_array() || methods.empty()) throw Failure("methods: expected a non-empty array");
    for (size_t i = 0; i < methods.size(); ++i) {
      const std::string base = "methods[" + std::to_string(i) + "]";
      const json& jm = methods[i];
      if (!jm.is_object() || !jm.contains("method") || !jm["method"].is_string())
        throw Failure(base + ".method: expected a method name");
      const Result<LidMethod> m = lid_method_from_name(jm["method"].get<std::string>());
      if (!m) throw Failure(base + ".method: unknown method '" + jm["method"].get<std::string>() + "'; expected one of " + lid_method_list());
      MethodCalibration mc;
      mc.method = *m;
      for (Side s : {Side::left, Side::right}) {
        const std::string eb = base + "." + side_name(s);
        if (!jm.contains(side_name(s))) throw Failure(eb + ": missing");
        mc.eyes[size_t(s)].upper = table_from(jm[side_name(s)].value("upper", json()), eb + ".upper");
        mc.eyes[size_t(s)].lower = table_from(jm[side_name(s)].value("lower", json()), eb + ".lower");
      }
      c.methods.push_back(mc);
    }
    if (const Result<void> ok = validate_calibration(c); !ok) throw Failure(ok.error().message);
    return c;
  } catch (const Failure& f) {
    return Error{name + ": " + f.what()};
  } catch (const json::exception& e) {
    return Error{name + ": " + e.what()};
  }
}

Result<CalibrationTargets> read_calibration_targets_csv(const std::filesystem::path& path, const LoadLimits& limits) {
  Result<std::string> text = detail::read_file_bytes(path, limits.max_file_bytes);
  if (!text) return text.error();
  return parse_calibration_targets_csv(path.string(), std::move(*text), limits);
}

Result<CalibrationTargets> parse_calibration_targets_csv(const std::string& name, std::string text, const LoadLimits& limits) {
  const std::filesystem::path path(name);
  Result<csv::Table> t = csv::parse(name, std::move(text), limits.max_csv_rows, limits.max_file_bytes);
  if (!t) return t.error();
  const std::vector<std::string_view> want = {"pitch_deg", "upper_mm", "lower_mm"};
  if (t->header != want)
    return Error{path.string() + ":" + std::to_string(t->header_line) + ": header: expected pitch_deg,upper_mm,lower_mm"};
  std::vector<CalibrationRow> rows;
  for (const csv::Row& r : t->rows) {
    if (r.cells.size() != 3)
      return Error{path.string() + ":" + std::to_string(r.line) + ": expected 3 columns (pitch_deg,upper_mm,lower_mm), got " +
                   std::to_string(r.cells.size())};
    CalibrationRow row;
    double* out[3] = {&row.pitch_deg, &row.upper_mm, &row.lower_mm};
    for (size_t c = 0; c < 3; ++c) {
      Result<double> v = csv::number(*t, r, c);
      if (!v) return v.error();
      *out[c] = *v;
    }
    if (!rows.empty() && !(row.pitch_deg > rows.back().pitch_deg))
      return Error{csv::where(*t, r, 0) + "expected pitch_deg to increase strictly from row to row"};
    rows.push_back(row);
  }
  Result<CalibrationTargets> targets = targets_from_rows(path.stem().string(), std::move(rows));
  if (!targets) return Error{path.string() + ": " + targets.error().message};
  return targets;
}

}  // namespace palpebra::io
