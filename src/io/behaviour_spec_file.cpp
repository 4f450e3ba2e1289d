// Behaviour spec files: TOML (toml++) and JSON (nlohmann_json) are both read
// into one small tree that remembers each value's line and column, then walked
// once, so the two formats accept exactly the same fields and report errors the
// same way ("file:line:column: field: what was expected"). toml++ gives the
// positions itself; for JSON the tree is built from nlohmann's SAX events while
// a cursor steps through the same text to the token each event came from.
#include "palpebra/io/behaviour_spec_file.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <tuple>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <span>
#include <sstream>
#include <toml++/toml.h>

#include "palpebra/expressions/expression_text.hpp"
#include "nesting_depth.hpp"
#include "read_file.hpp"

namespace palpebra::io {

namespace {

struct Member;  // a table's key and value (a struct, not std::pair, so Value may hold them while incomplete)

struct Value {
  enum class Type { table, array, number, boolean, string, other } type = Type::other;
  double number = 0;
  bool integer = false;
  uint64_t unsigned_integer = 0;  // exact value of a non-negative integer
  bool boolean = false;
  std::string string;
  std::vector<Value> array;
  std::vector<Member> table;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based, in characters
};

struct Member {
  std::string key;
  Value value;
};

// Past the nesting_depth limit (toml++ bounds arrays and inline tables, not
// dotted table headers such as [a.b.c.d...]).
struct TooDeep {
  int line = 0, column = 0;
};

// ---- TOML -> Value
Value from_toml(const toml::node& n, size_t depth, size_t max_depth) {
  Value v;
  v.line = static_cast<int>(n.source().begin.line);
  v.column = static_cast<int>(n.source().begin.column);
  if (depth > max_depth) throw TooDeep{v.line, v.column};
  if (const toml::table* t = n.as_table()) {
    v.type = Value::Type::table;
    for (const auto& [k, child] : *t) v.table.push_back(Member{std::string(k.str()), from_toml(child, depth + 1, max_depth)});
  } else if (const toml::array* a = n.as_array()) {
    v.type = Value::Type::array;
    for (const toml::node& child : *a) v.array.push_back(from_toml(child, depth + 1, max_depth));
  } else if (const auto* i = n.as_integer()) {
    v.type = Value::Type::number;
    v.number = static_cast<double>(i->get());
    v.integer = true;
    if (i->get() >= 0) v.unsigned_integer = static_cast<uint64_t>(i->get());
  } else if (const auto* d = n.as_floating_point()) {
    v.type = Value::Type::number;
    v.number = d->get();
  } else if (const auto* b = n.as_boolean()) {
    v.type = Value::Type::boolean;
    v.boolean = b->get();
  } else if (const auto* s = n.as_string()) {
    v.type = Value::Type::string;
    v.string = s->get();
  }
  return v;
}

// ---- JSON -> Value
// Line and column of the tokens of a JSON text, in the order nlohmann's SAX
// parser reports them. Only used on text the parser has accepted up to the
// event, so it needs no error handling of its own.
class JsonCursor {
 public:
  explicit JsonCursor(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // nlohmann skips a UTF-8 BOM too
  }
  // The position of the next token (a value, a key or a bracket), which is then skipped.
  std::pair<int, int> next() {
    while (pos_ < text_.size() && std::strchr(" \t\r\n,:", text_[pos_])) step();
    const std::pair<int, int> at{line_, column_};
    if (pos_ >= text_.size()) return at;
    const char c = text_[pos_];
    if (c == '"') {
      step();
      while (pos_ < text_.size() && text_[pos_] != '"') {
        if (text_[pos_] == '\\') step();
        step();
      }
      step();
    } else if (std::strchr("{}[]", c)) {
      step();
    } else {
      while (pos_ < text_.size() && !std::strchr(" \t\r\n,:]}", text_[pos_])) step();
    }
    return at;
  }
  // Line and column of byte `offset` (for syntax errors).
  std::pair<int, int> at(size_t offset) const {
    int line = 1, column = 1;
    for (size_t i = 0; i < offset && i < text_.size(); ++i) advance(text_[i], line, column);
    return {line, column};
  }

 private:
  static void advance(char c, int& line, int& column) {
    if (c == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {  // not a UTF-8 continuation byte
      ++column;
    }
  }
  void step() {
    if (pos_ < text_.size()) advance(text_[pos_++], line_, column_);
  }
  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1, column_ = 1;
};

// nlohmann SAX handler building the Value tree, with positions, in file order.
class JsonBuilder {
 public:
  using json = nlohmann::json;
  JsonBuilder(std::string_view text, std::string name) : cursor_(text), name_(std::move(name)) {}

  bool null() { return scalar(Value{}); }
  bool boolean(bool b) {
    Value v;
    v.type = Value::Type::boolean;
    v.boolean = b;
    return scalar(std::move(v));
  }
  bool number_integer(json::number_integer_t i) {
    return integer(static_cast<double>(i), i >= 0 ? static_cast<uint64_t>(i) : 0);
  }
  bool number_unsigned(json::number_unsigned_t u) { return integer(static_cast<double>(u), u); }
  bool number_float(json::number_float_t d, const json::string_t&) {
    Value v;
    v.type = Value::Type::number;
    v.number = d;
    return scalar(std::move(v));
  }
  bool string(json::string_t& str) {
    Value v;
    v.type = Value::Type::string;
    v.string = str;
    return scalar(std::move(v));
  }
  bool binary(json::binary_t&) { return scalar(Value{}); }
  bool start_object(std::size_t) { return open(Value::Type::table); }
  bool key(json::string_t& k) {
    cursor_.next();
    keys_.back() = k;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(Value::Type::array); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    // nlohmann's position counts the characters read, the offending one included.
    const auto [line, column] = cursor_.at(position > 0 ? position - 1 : 0);
    error_ = name_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": not valid JSON: " + e.what();
    return false;
  }

  const std::string& error() const { return error_; }
  Value take_root() { return std::move(root_); }

 private:
  // An integer literal: its value, and as unsigned when it is not negative (0 otherwise).
  bool integer(double value, uint64_t unsigned_value) {
    Value v;
    v.type = Value::Type::number;
    v.number = value;
    v.integer = true;
    v.unsigned_integer = unsigned_value;
    return scalar(std::move(v));
  }
  bool scalar(Value v) {
    std::tie(v.line, v.column) = cursor_.next();
    add(std::move(v));
    return true;
  }
  bool open(Value::Type type) {
    Value v;
    v.type = type;
    std::tie(v.line, v.column) = cursor_.next();
    stack_.push_back(std::move(v));
    keys_.emplace_back();
    return true;
  }
  bool close() {
    cursor_.next();
    Value v = std::move(stack_.back());
    stack_.pop_back();
    keys_.pop_back();
    add(std::move(v));
    return true;
  }
  void add(Value v) {
    if (stack_.empty()) {
      root_ = std::move(v);
    } else if (stack_.back().type == Value::Type::table) {
      stack_.back().table.push_back(Member{keys_.back(), std::move(v)});
    } else {
      stack_.back().array.push_back(std::move(v));
    }
  }
  JsonCursor cursor_;
  std::string name_, error_;
  std::vector<Value> stack_;       // the open objects and arrays
  std::vector<std::string> keys_;  // per open level: the key of the member being read
  Value root_;
};

// ---- the sections of plain fields: each field's key in the file and the
// member it sets, in the order the file's fields are checked and listed.
template <class S, class T>
struct Field {
  const char* key;
  T S::*member;
};

constexpr Field<BehaviourSwitches, bool> kSwitchFields[] = {
    {"blinks", &BehaviourSwitches::blinks},
    {"gaze_evoked_blinks", &BehaviourSwitches::gaze_evoked_blinks},
    {"lid_saccades", &BehaviourSwitches::lid_saccades},
    {"micro_movements", &BehaviourSwitches::micro_movements},
    {"blink_eye_dip", &BehaviourSwitches::blink_eye_dip},
    {"lid_drift", &BehaviourSwitches::lid_drift},
};
constexpr Field<GazeLimits, double> kLimitFields[] = {
    {"horizontal_deg", &GazeLimits::horizontal_deg},
    {"up_deg", &GazeLimits::up_deg},
    {"down_deg", &GazeLimits::down_deg},
};
constexpr Field<MainSequence, double> kMainSequenceFields[] = {
    {"duration_slope_ms_per_deg", &MainSequence::duration_slope_ms_per_deg},
    {"duration_intercept_ms", &MainSequence::duration_intercept_ms},
    {"peak_velocity_max_deg_s", &MainSequence::peak_velocity_max_deg_s},
    {"peak_velocity_scale_deg", &MainSequence::peak_velocity_scale_deg},
};
constexpr Field<BlinkParams, double> kBlinkFields[] = {
    {"rate_per_min", &BlinkParams::rate_per_min},
    {"interval_log_sigma", &BlinkParams::interval_log_sigma},
    {"closing_ms_primary", &BlinkParams::closing_ms_primary},
    {"closing_ms_up30", &BlinkParams::closing_ms_up30},
    {"closing_ms_down30", &BlinkParams::closing_ms_down30},
    {"closing_jitter", &BlinkParams::closing_jitter},
    {"hold_ms", &BlinkParams::hold_ms},
    {"opening_ratio", &BlinkParams::opening_ratio},
    {"opening_ratio_jitter", &BlinkParams::opening_ratio_jitter},
    {"dip_min_deg", &BlinkParams::dip_min_deg},
    {"dip_max_deg", &BlinkParams::dip_max_deg},
    {"dip_nasal_ratio", &BlinkParams::dip_nasal_ratio},
};
constexpr Field<LidSaccadeParams, double> kLidFields[] = {
    {"latency_ms", &LidSaccadeParams::latency_ms},
    {"down_gain", &LidSaccadeParams::down_gain},
    {"up_gain", &LidSaccadeParams::up_gain},
    {"down_velocity_limit_deg_s", &LidSaccadeParams::down_velocity_limit_deg_s},
    {"up_velocity_limit_deg_s", &LidSaccadeParams::up_velocity_limit_deg_s},
    {"settle_time_constant_ms", &LidSaccadeParams::settle_time_constant_ms},
};
constexpr Field<FixationalParams, double> kFixationalFields[] = {
    {"drift_rms_deg", &FixationalParams::drift_rms_deg},
    {"grid_hz", &FixationalParams::grid_hz},
    {"microsaccade_rate_hz", &FixationalParams::microsaccade_rate_hz},
    {"microsaccade_min_deg", &FixationalParams::microsaccade_min_deg},
    {"microsaccade_max_deg", &FixationalParams::microsaccade_max_deg},
};
constexpr Field<PursuitParams, double> kPursuitFields[] = {
    {"gain", &PursuitParams::gain},
    {"catch_up_threshold_deg", &PursuitParams::catch_up_threshold_deg},
    {"refractory_ms", &PursuitParams::refractory_ms},
};
constexpr Field<GazeEvokedBlinkParams, double> kGazeEvokedFields[] = {
    {"threshold_deg", &GazeEvokedBlinkParams::threshold_deg},
    {"base_probability", &GazeEvokedBlinkParams::base_probability},
    {"slope_per_deg", &GazeEvokedBlinkParams::slope_per_deg},
    {"max_probability", &GazeEvokedBlinkParams::max_probability},
};
constexpr Field<LidDriftParams, double> kLidDriftFields[] = {
    {"rms_deg", &LidDriftParams::rms_deg},
    {"time_constant_s", &LidDriftParams::time_constant_s},
};
// [pupil]'s plain fields; its light steps ([[pupil.light]]) are read apart.
constexpr Field<PupilParams, double> kPupilFields[] = {
    {"light_cd_m2", &PupilParams::light_cd_m2},
    {"field_deg", &PupilParams::field_deg},
    {"age_years", &PupilParams::age_years},
    {"latency_s", &PupilParams::latency_s},
    {"constriction_time_constant_s", &PupilParams::constriction_time_constant_s},
    {"redilation_time_constant_s", &PupilParams::redilation_time_constant_s},
    {"near_mm_per_dioptre", &PupilParams::near_mm_per_dioptre},
    {"hippus_rms_mm", &PupilParams::hippus_rms_mm},
    {"hippus_time_constant_s", &PupilParams::hippus_time_constant_s},
};

// ---- the walker
class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void fail(const Value& at, const std::string& field, const std::string& what) const {
    std::ostringstream m;
    m << name_;
    if (at.line > 0) m << ":" << at.line << ":" << at.column;
    m << ": " << field << ": " << what;
    throw Failure(m.str());
  }

  // Checks that every key of `t` is in `known`.
  void only(const Value& t, const std::string& field, std::initializer_list<const char*> known) const {
    only(t, field, std::span<const char* const>(known.begin(), known.size()));
  }
  void only(const Value& t, const std::string& field, std::span<const char* const> known) const {
    for (const auto& [k, v] : t.table) {
      bool ok = false;
      for (const char* n : known) ok = ok || k == n;
      if (!ok) {
        std::string list;
        for (const char* n : known) list += std::string(list.empty() ? "" : ", ") + n;
        fail(v, join(field, k), "unknown field (expected one of: " + list + ")");
      }
    }
  }
  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
  static const Value* find(const Value& t, const char* key) {
    for (const auto& [k, v] : t.table)
      if (k == key) return &v;
    return nullptr;
  }
  const Value& table(const Value& v, const std::string& field) const {
    if (v.type != Value::Type::table) fail(v, field, "expected a table");
    return v;
  }
  void number(const Value& t, const std::string& field, const char* key, double& out) const {
    if (const Value* v = find(t, key)) {
      if (v->type != Value::Type::number) fail(*v, join(field, key), "expected a number");
      out = v->number;
    }
  }
  void boolean(const Value& t, const std::string& field, const char* key, bool& out) const {
    if (const Value* v = find(t, key)) {
      if (v->type != Value::Type::boolean) fail(*v, join(field, key), "expected true or false");
      out = v->boolean;
    }
  }
  void plain(const Value& t, const std::string& field, const char* key, double& out) const { number(t, field, key, out); }
  void plain(const Value& t, const std::string& field, const char* key, bool& out) const { boolean(t, field, key, out); }
  // A table of plain fields (the section tables below): only its fields, each
  // read into its member when present.
  template <class S, class T, size_t N>
  void section(const Value& root, const char* name, S& out, const Field<S, T> (&fields)[N]) const {
    const Value* v = find(root, name);
    if (!v) return;
    const Value& t = table(*v, name);
    std::array<const char*, N> keys;
    for (size_t i = 0; i < N; ++i) keys[i] = fields[i].key;
    only(t, name, keys);
    for (const Field<S, T>& f : fields) plain(t, name, f.key, out.*f.member);
  }
  Vec3 point(const Value& v, const std::string& field) const {
    if (v.type != Value::Type::array || v.array.size() != 3) fail(v, field, "expected an array of 3 numbers (mm)");
    Vec3 p;
    for (int i = 0; i < 3; ++i) {
      if (v.array[i].type != Value::Type::number) fail(v.array[i], field, "expected an array of 3 numbers (mm)");
      p[i] = static_cast<float>(v.array[i].number);
    }
    return p;
  }
  template <class E>
  E enumeration(const Value& v, const std::string& field, std::initializer_list<std::pair<const char*, E>> names) const {
    std::string list;
    for (const auto& [n, e] : names) {
      if (v.type == Value::Type::string && v.string == n) return e;
      list += std::string(list.empty() ? "" : ", ") + "\"" + n + "\"";
    }
    fail(v, field, "expected one of " + list);
  }
  GazeMode mode(const Value& v, const std::string& field) const {
    return enumeration<GazeMode>(
        v, field,
        {{"listening", GazeMode::listening}, {"talking", GazeMode::talking}, {"thinking", GazeMode::thinking}});
  }

  BehaviourSpec read(const Value& root) const {
    BehaviourSpec s;
    table(root, "(top level)");
    only(root, "",
         {"duration_s", "fps", "seed", "mode", "partner_mm", "timeline", "blink_times_s", "switches", "limits",
          "main_sequence", "saccade_skew", "blink", "lid", "fixational", "pursuit", "gaze_evoked", "lid_drift",
          "idle", "expression", "pupil"});
    number(root, "", "duration_s", s.duration_s);
    number(root, "", "fps", s.fps);
    if (const Value* v = find(root, "seed")) {
      if (v->type != Value::Type::number || !v->integer || v->number < 0)
        fail(*v, "seed", "expected a non-negative integer");
      s.seed = v->unsigned_integer;
    }
    if (const Value* v = find(root, "mode")) s.mode = mode(*v, "mode");
    if (const Value* v = find(root, "partner_mm")) s.partner_mm = point(*v, "partner_mm");
    number(root, "", "saccade_skew", s.saccade_skew);
    if (const Value* v = find(root, "blink_times_s")) {
      if (v->type != Value::Type::array) fail(*v, "blink_times_s", "expected an array of times (s)");
      for (size_t i = 0; i < v->array.size(); ++i) {
        if (v->array[i].type != Value::Type::number)
          fail(v->array[i], "blink_times_s[" + std::to_string(i) + "]", "expected a number (s)");
        s.blink_times_s.push_back(v->array[i].number);
      }
    }
    section(root, "switches", s.switches, kSwitchFields);
    section(root, "limits", s.limits, kLimitFields);
    section(root, "main_sequence", s.main_sequence, kMainSequenceFields);
    section(root, "blink", s.blink, kBlinkFields);
    section(root, "lid", s.lid, kLidFields);
    section(root, "fixational", s.fixational, kFixationalFields);
    section(root, "pursuit", s.pursuit, kPursuitFields);
    section(root, "gaze_evoked", s.gaze_evoked, kGazeEvokedFields);
    section(root, "lid_drift", s.lid_drift, kLidDriftFields);
    if (const Value* v = find(root, "pupil")) pupil(*v, s.pupil);
    if (const Value* v = find(root, "idle")) {
      const Value& t = table(*v, "idle");
      // Starts from the mode's parameters; the file overrides some.
      IdleGazeParams p = idle_gaze_params(s.mode);
      if (const Value* base = find(t, "like")) p = idle_gaze_params(mode(*base, "idle.like"));
      only(t, "idle", {"like", "mutual_interval_mean_s", "away_interval_mean_s", "return_probability",
                       "interval_log_sigma", "direction_weights", "max_offset_deg"});
      number(t, "idle", "mutual_interval_mean_s", p.mutual_interval_mean_s);
      number(t, "idle", "away_interval_mean_s", p.away_interval_mean_s);
      number(t, "idle", "return_probability", p.return_probability);
      number(t, "idle", "interval_log_sigma", p.interval_log_sigma);
      number(t, "idle", "max_offset_deg", p.max_offset_deg);
      if (const Value* w = find(t, "direction_weights")) {
        if (w->type != Value::Type::array || w->array.size() != 8)
          fail(*w, "idle.direction_weights", "expected an array of 8 numbers (bins 0, 45, ..., 315 deg)");
        for (size_t i = 0; i < 8; ++i) {
          if (w->array[i].type != Value::Type::number)
            fail(w->array[i], "idle.direction_weights[" + std::to_string(i) + "]", "expected a number");
          p.direction_weights[i] = w->array[i].number;
        }
      }
      s.idle = p;
    }
    if (const Value* v = find(root, "timeline")) {
      if (v->type != Value::Type::array) fail(*v, "timeline", "expected an array of events");
      for (size_t i = 0; i < v->array.size(); ++i) s.timeline.push_back(event(v->array[i], i));
    }
    if (const Value* v = find(root, "expression")) {
      if (v->type != Value::Type::array) fail(*v, "expression", "expected an array of expression entries ([[expression]])");
      for (size_t i = 0; i < v->array.size(); ++i) s.expressions.push_back(expression(v->array[i], i));
    }
    return s;
  }

  // [pupil]: the light level (light_cd_m2, and [[pupil.light]] steps {t_s, cd_m2})
  // and the pupil model's constants (behaviour/pupil.hpp); ranges in validate().
  void pupil(const Value& v, PupilParams& p) const {
    const Value& t = table(v, "pupil");
    std::array<const char*, std::size(kPupilFields) + 1> keys;
    for (size_t i = 0; i < std::size(kPupilFields); ++i) keys[i] = kPupilFields[i].key;
    keys.back() = "light";
    only(t, "pupil", keys);
    for (const auto& f : kPupilFields) plain(t, "pupil", f.key, p.*f.member);
    if (const Value* l = find(t, "light")) {
      if (l->type != Value::Type::array) fail(*l, "pupil.light", "expected an array of {t_s, cd_m2} steps");
      for (size_t i = 0; i < l->array.size(); ++i) {
        const std::string f = "pupil.light[" + std::to_string(i) + "]";
        const Value& e = table(l->array[i], f);
        only(e, f, {"t_s", "cd_m2"});
        if (!find(e, "t_s")) fail(e, f, "missing t_s (when the light changes, s)");
        if (!find(e, "cd_m2")) fail(e, f, "missing cd_m2 (the luminance from t_s on, cd/m^2)");
        LightStep step;
        number(e, f, "t_s", step.t_s);
        number(e, f, "cd_m2", step.cd_m2);
        p.light_steps.push_back(step);
      }
    }
  }

  // [[expression]]: t_s, emotion (+ intensity) and/or au, onset_s, hold_s, offset_s.
  ExpressionEvent expression(const Value& v, size_t i) const {
    const std::string f = "expression[" + std::to_string(i) + "]";
    const Value& t = table(v, f);
    only(t, f, {"t_s", "emotion", "intensity", "au", "onset_s", "hold_s", "offset_s"});
    ExpressionEvent e;
    if (!find(t, "t_s")) fail(t, f, "missing t_s (when the expression's onset starts, s)");
    number(t, f, "t_s", e.t_s);
    if (!(e.t_s >= 0 && e.t_s <= 1e6)) fail(*find(t, "t_s"), f + ".t_s", "expected a time in [0, 1e6] s");
    const Value* em = find(t, "emotion");
    const Value* au = find(t, "au");
    if (!em && !au) fail(t, f, "expected emotion = \"NAME\" and/or au = \"AU:intensity,...\"");
    if (find(t, "intensity") && !em) fail(*find(t, "intensity"), f + ".intensity", "intensity goes with emotion");
    if (em) {
      if (em->type != Value::Type::string) fail(*em, f + ".emotion", "expected a string (" + supported_emotions() + ")");
      const std::optional<Emotion> which = emotion_from_name(em->string);
      if (!which) fail(*em, f + ".emotion", "unknown emotion '" + em->string + "'; expected one of " + supported_emotions());
      double intensity = 1;
      number(t, f, "intensity", intensity);
      Result<Expression> x = emotion_expression(*which, intensity);
      if (!x) fail(find(t, "intensity") ? *find(t, "intensity") : *em, f + ".intensity", "expected an intensity in [0, 1]");
      e.peak = *x;
    }
    if (au) {
      if (au->type != Value::Type::string) fail(*au, f + ".au", "expected a string such as \"1:0.5,5L:1\"");
      Result<Expression> x = parse_action_units(au->string);
      if (!x) fail(*au, f + ".au", x.error().message);
      e.peak = combine_expressions(e.peak, *x);
    }
    auto duration = [&](const char* key, double& out, bool allow_inf) {
      if (const Value* d = find(t, key)) {
        number(t, f, key, out);
        if (!(out >= 0) || (!allow_inf && !std::isfinite(out)))
          fail(*d, join(f, key), "expected a duration >= 0 s");
      }
    };
    duration("onset_s", e.onset_s, false);
    duration("hold_s", e.hold_s, true);
    duration("offset_s", e.offset_s, false);
    return e;
  }

  TargetEvent event(const Value& v, size_t i) const {
    const std::string f = "timeline[" + std::to_string(i) + "]";
    const Value& t = table(v, f);
    only(t, f, {"t_s", "kind", "point_mm", "path", "interpolation", "mode"});
    TargetEvent e;
    const Value* ts = find(t, "t_s");
    if (!ts) fail(t, f, "missing t_s (the event's start time, s)");
    number(t, f, "t_s", e.t_s);
    const Value* kind = find(t, "kind");
    if (!kind) fail(t, f, "missing kind (\"fixate\", \"pursue\" (or \"moving\") or \"idle\")");
    // "moving" (the word of issue #5: a moving target with a path) is another
    // name for "pursue".
    e.kind = enumeration<TargetKind>(*kind, f + ".kind",
                                     {{"fixate", TargetKind::fixate},
                                      {"pursue", TargetKind::pursue},
                                      {"moving", TargetKind::pursue},
                                      {"idle", TargetKind::idle}});
    if (const Value* p = find(t, "point_mm")) e.point_mm = point(*p, f + ".point_mm");
    if (e.kind == TargetKind::fixate && !e.point_mm) fail(t, f, "a fixate event needs point_mm");
    if (const Value* m = find(t, "mode")) e.mode = mode(*m, f + ".mode");
    if (const Value* ip = find(t, "interpolation"))
      e.interpolation = enumeration<PathInterpolation>(
          *ip, f + ".interpolation", {{"linear", PathInterpolation::linear}, {"cubic", PathInterpolation::cubic}});
    if (const Value* path = find(t, "path")) {
      if (path->type != Value::Type::array) fail(*path, f + ".path", "expected an array of {t_s, point_mm} keys");
      for (size_t k = 0; k < path->array.size(); ++k) {
        const std::string pk = f + ".path[" + std::to_string(k) + "]";
        const Value& key = table(path->array[k], pk);
        only(key, pk, {"t_s", "point_mm"});
        PathKey pkey;
        const Value* kt = find(key, "t_s");
        const Value* kp = find(key, "point_mm");
        if (!kt || !kp) fail(key, pk, "expected t_s and point_mm");
        number(key, pk, "t_s", pkey.t_s);
        pkey.point_mm = point(*kp, pk + ".point_mm");
        e.path.push_back(pkey);
      }
    }
    if (e.kind == TargetKind::pursue && e.path.empty()) fail(t, f, "a pursue (moving) event needs a path of at least one key");
    return e;
  }

 private:
  std::string name_;
};

// The value a validate() message's field path ("timeline[1].path[0].t_s")
// names, or the closest enclosing value the file has (a field left at its
// default has no position of its own); nullptr when not even the first step
// is in the file.
const Value* value_at(const Value& root, std::string_view path) {
  const Value* at = &root;
  const Value* found = nullptr;
  size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string_view::npos || at->type != Value::Type::array) break;
      size_t index = 0;
      const auto [p, ec] = std::from_chars(path.data() + i + 1, path.data() + close, index);
      if (ec != std::errc() || index >= at->array.size()) break;
      at = &at->array[index];
      i = close + 1;
    } else {
      const size_t end = std::min(path.find('.', i), path.find('[', i));
      const std::string_view key = path.substr(i, end == std::string_view::npos ? std::string_view::npos : end - i);
      if (at->type != Value::Type::table) break;
      const Value* next = nullptr;
      for (const auto& [k, v] : at->table)
        if (k == key) next = &v;
      if (!next) break;
      at = next;
      i = end == std::string_view::npos ? path.size() : end;
    }
    found = at;
  }
  return found;
}

Result<BehaviourSpec> finish(const Value& root, const std::string& name) {
  try {
    BehaviourSpec s = Reader(name).read(root);
    Result<void> ok = validate(s);
    if (!ok) {
      // validate() names the field first ("fps: expected ..."): give its place in the file.
      const std::string& m = ok.error().message;
      const Value* v = value_at(root, std::string_view(m).substr(0, m.find(':')));
      if (v && v->line > 0)
        return Error{name + ":" + std::to_string(v->line) + ":" + std::to_string(v->column) + ": " + m};
      return Error{name + ": " + m};
    }
    return s;
  } catch (const Failure& f) {
    return Error{f.what()};
  }
}

}  // namespace

Result<BehaviourSpec> parse_behaviour_spec_toml(std::string_view text, const std::string& name, const LoadLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    return Error{name + ": " + over_limit("the text has " + std::to_string(text.size()) + " bytes", "file_bytes",
                                          limits.max_file_bytes)};
  Value root;
  try {
    const toml::table t = toml::parse(text, std::string_view(name));
    root = from_toml(t, 0, limits.max_nesting_depth);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << name << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    return Error{m.str()};
  } catch (const TooDeep& d) {
    return Error{name + ":" + std::to_string(d.line) + ":" + std::to_string(d.column) + ": " +
                 over_limit("tables/arrays nest more than " + std::to_string(limits.max_nesting_depth) + " deep",
                            "nesting_depth", limits.max_nesting_depth)};
  }
  return finish(root, name);
}

Result<BehaviourSpec> parse_behaviour_spec_json(std::string_view text, const std::string& name, const LoadLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    return Error{name + ": " + over_limit("the text has " + std::to_string(text.size()) + " bytes", "file_bytes",
                                          limits.max_file_bytes)};
  if (auto r = detail::check_nesting_depth(text, name, limits.max_nesting_depth); !r) return r.error();
  JsonBuilder builder(text, name);
  bool parsed = false;
  try {
    parsed = nlohmann::json::sax_parse(text, &builder);
  } catch (const nlohmann::json::exception& e) {
    return Error{name + ": not valid JSON: " + e.what()};
  }
  if (!parsed) return Error{builder.error().empty() ? name + ": not valid JSON" : builder.error()};
  return finish(builder.take_root(), name);
}

Result<BehaviourSpec> load_behaviour_spec(const std::filesystem::path& path, const LoadLimits& limits) {
  const std::string name = path.string();
  const std::string ext = path.extension().string();
  if (ext != ".toml" && ext != ".json")
    return Error{name + ": unknown behaviour spec format '" + ext + "' (expected .toml or .json)"};
  Result<std::string> text = detail::read_file_bytes(path, limits.max_file_bytes);
  if (!text) return text.error();
  if (ext == ".toml") return parse_behaviour_spec_toml(*text, name, limits);
  return parse_behaviour_spec_json(*text, name, limits);
}

}  // namespace palpebra::io
