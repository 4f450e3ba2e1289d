// palpebra/expressions/emotion.hpp: the six basic emotions (Ekman & Friesen) as
// presets over the eye-region action units, each with an intensity.
//
//   surprise   AU1 + AU2 + AU5
//   fear       AU1 + AU2 + AU4 + AU5 + AU7
//   anger      AU4 + AU5 + AU7
//   sadness    AU1 + AU4
//   happiness  AU6 + a little AU7
//   disgust    AU4 + AU9
// (the eye-region part of the EMFACS prototypes). The weights of each AU within
// a preset are in emotion.cpp; the preset at intensity s is those weights × s.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "palpebra/error.hpp"
#include "palpebra/expressions/expression_state.hpp"

namespace palpebra {

enum class Emotion { surprise, fear, anger, sadness, happiness, disgust };
inline constexpr std::array<Emotion, 6> kAllEmotions = {Emotion::surprise,  Emotion::fear,      Emotion::anger,
                                                        Emotion::sadness,   Emotion::happiness, Emotion::disgust};

const char* emotion_name(Emotion e);
std::optional<Emotion> emotion_from_name(std::string_view name);
// "surprise, fear, anger, sadness, happiness, disgust": for error messages.
std::string supported_emotions();

// The preset at `intensity` (both sides). Errors when intensity is not finite
// or outside [0, 1].
Result<Expression> emotion_expression(Emotion e, double intensity);

}  // namespace palpebra
