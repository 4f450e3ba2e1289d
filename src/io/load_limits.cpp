// Load limits: the process-wide defaults and the "name=value" settings parser.
#include "palpebra/io/load_limits.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <mutex>

namespace palpebra::io {

namespace {

std::mutex& defaults_mutex() {
  static std::mutex m;
  return m;
}
LoadLimits& defaults() {
  static LoadLimits limits;
  return limits;
}

struct LimitField {
  const char* name;
  const char* api_field;
  size_t LoadLimits::*member;
};
constexpr std::array<LimitField, 6> kFields = {{
    {"file_bytes", "max_file_bytes", &LoadLimits::max_file_bytes},
    {"vertices", "max_vertices", &LoadLimits::max_vertices},
    {"triangles", "max_triangles", &LoadLimits::max_triangles},
    {"csv_rows", "max_csv_rows", &LoadLimits::max_csv_rows},
    {"nesting_depth", "max_nesting_depth", &LoadLimits::max_nesting_depth},
    {"gltf_nodes", "max_gltf_nodes", &LoadLimits::max_gltf_nodes},
}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// "5e6", "1000", "512Mi", "2G" -> a whole number (at most 2^53, exact in double).
bool parse_count(std::string_view s, size_t& out) {
  double scale = 1;
  static constexpr std::pair<const char*, double> suffixes[] = {
      {"Ki", 1024.0}, {"Mi", 1024.0 * 1024}, {"Gi", 1024.0 * 1024 * 1024}, {"k", 1e3}, {"K", 1e3}, {"M", 1e6}, {"G", 1e9}};
  for (const auto& [suffix, factor] : suffixes) {
    const std::string_view sv(suffix);
    if (s.size() > sv.size() && s.substr(s.size() - sv.size()) == sv) {
      scale = factor;
      s.remove_suffix(sv.size());
      break;
    }
  }
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size()) return false;
  v *= scale;
  if (!std::isfinite(v) || v < 0 || v > 9007199254740992.0 || v != std::floor(v)) return false;
  out = static_cast<size_t>(v);
  return true;
}

}  // namespace

LoadLimits default_load_limits() {
  std::lock_guard<std::mutex> lock(defaults_mutex());
  return defaults();
}

void set_default_load_limits(const LoadLimits& limits) {
  std::lock_guard<std::mutex> lock(defaults_mutex());
  defaults() = limits;
}

std::string load_limit_names() {
  std::string out;
  for (const LimitField& f : kFields) out += std::string(out.empty() ? "" : ", ") + f.name;
  return out;
}

Result<void> apply_limit_settings(LoadLimits& limits, std::string_view settings) {
  LoadLimits changed = limits;
  size_t start = 0;
  while (start <= settings.size()) {
    size_t comma = settings.find(',', start);
    if (comma == std::string_view::npos) comma = settings.size();
    const std::string_view item = trim(settings.substr(start, comma - start));
    start = comma + 1;
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    if (eq == std::string_view::npos)
      return Error{"limit '" + std::string(item) + "': expected name=value with a name among " + load_limit_names()};
    const std::string_view name = trim(item.substr(0, eq)), value = trim(item.substr(eq + 1));
    const LimitField* field = nullptr;
    for (const LimitField& f : kFields)
      if (name == f.name) field = &f;
    if (!field)
      return Error{"limit '" + std::string(item) + "': unknown limit '" + std::string(name) + "', expected one of " +
                   load_limit_names()};
    size_t n = 0;
    if (!parse_count(value, n))
      return Error{"limit '" + std::string(item) + "': '" + std::string(value) +
                   "' is not a whole number >= 0 (write it as 5000000, 5e6, 5M or 512Mi)"};
    changed.*(field->member) = n;
  }
  limits = changed;
  return {};
}

std::string over_limit(std::string_view what, std::string_view name, size_t limit) {
  const char* api = "?";
  for (const LimitField& f : kFields)
    if (name == f.name) api = f.api_field;
  const std::string n(name);
  return std::string(what) + ": over the limit " + n + "=" + std::to_string(limit) + " (raise it with --limit " + n +
         "=N, PALPEBRA_LIMITS=" + n + "=N or LoadLimits::" + api + ")";
}

}  // namespace palpebra::io
