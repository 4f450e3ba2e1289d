// The six basic emotions as presets over the eye-region action units.
#include "palpebra/expressions/emotion.hpp"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace palpebra {

const char* emotion_name(Emotion e) {
  switch (e) {
    case Emotion::surprise: return "surprise";
    case Emotion::fear: return "fear";
    case Emotion::anger: return "anger";
    case Emotion::sadness: return "sadness";
    case Emotion::happiness: return "happiness";
    case Emotion::disgust: return "disgust";
  }
  return "";
}

std::optional<Emotion> emotion_from_name(std::string_view name) {
  for (Emotion e : kAllEmotions)
    if (name == emotion_name(e)) return e;
  return std::nullopt;
}

std::string supported_emotions() {
  std::string s;
  for (Emotion e : kAllEmotions) {
    if (!s.empty()) s += ", ";
    s += emotion_name(e);
  }
  return s;
}

namespace {
// The AU weights of each preset at intensity 1. The AUs are the eye-region part
// of the EMFACS prototypes (issue #9); the weights are OUR CHOICE, made so that
// each preset keeps its signature when the AUs interact: anger's AU5 is small
// so that AU7's tightening wins and the lids narrow into a glare; fear's AU4
// pulls the raised brows together without lowering them below rest; the
// "little AU7" of happiness is a quarter.
std::vector<std::pair<ActionUnit, double>> preset(Emotion e) {
  using A = ActionUnit;
  switch (e) {
    case Emotion::surprise: return {{A::au1, 1.0}, {A::au2, 1.0}, {A::au5, 1.0}};
    case Emotion::fear: return {{A::au1, 1.0}, {A::au2, 0.7}, {A::au4, 0.5}, {A::au5, 1.0}, {A::au7, 0.4}};
    case Emotion::anger: return {{A::au4, 1.0}, {A::au5, 0.4}, {A::au7, 1.0}};
    case Emotion::sadness: return {{A::au1, 1.0}, {A::au4, 0.6}};
    case Emotion::happiness: return {{A::au6, 1.0}, {A::au7, 0.25}};
    case Emotion::disgust: return {{A::au4, 0.6}, {A::au9, 1.0}};
  }
  return {};
}
}  // namespace

Result<Expression> emotion_expression(Emotion e, double intensity) {
  if (!std::isfinite(intensity) || intensity < 0 || intensity > 1) {
    std::ostringstream m;
    m << "emotion " << emotion_name(e) << ": expected an intensity in [0, 1], got " << intensity;
    return Error{m.str()};
  }
  Expression x;
  for (const auto& [au, w] : preset(e)) x.set(au, w * intensity);
  return x;
}

}  // namespace palpebra
