// palpebra/expressions/lid_actions.hpp: what the lid action units do to the
// lid margins, and the limits of the lid muscles.
//
// AU5 (levator), AU7 (orbicularis, palpebral part) and AU6's push on the lower
// lid act through the lid muscles the gaze already drives: the eyelid engine
// converts each displacement below into a contraction of that lid's muscle (in
// the method's unit, solved on the head at primary gaze, as the calibration
// does: thesis eqs. 3.4/3.8) and adds it to the contraction the gaze table
// gives (thesis eq. 3.10), within the muscle's anatomical limit. The lid then
// sits where gaze put it, shifted by the AU; the globe contact and the blink
// act on that position.
#pragma once

namespace palpebra {

// Vertical displacement of the margin midpoint at intensity 1 (mm, + up).
inline constexpr double kAu5UpperLidMm = 3.2;   // ICT-FaceKit eyeWide: 3.2 mm (physiology.md, measured)
inline constexpr double kAu7UpperLidMm = -1.2;  // lid tightener: the upper lid lowers a little ...
inline constexpr double kAu7LowerLidMm = 1.6;   // ... the lower lid rises more: aperture −2.8 mm (OUR CHOICE, in 2-4 mm)
inline constexpr double kAu6LowerLidMm = 1.0;   // the raised cheek pushes the lower lid up (OUR CHOICE)
// Anatomical limits of the summed displacement from rest (mm). Levator
// excursion from full down- to full up-gaze is 17 ± 2.7 mm (physiology.md):
// the lid rises at most half of it above its primary position.
inline constexpr double kUpperLidHighestMm = 8.5;
inline constexpr double kUpperLidLowestMm = -8.5;
inline constexpr double kLowerLidLimitMm = 4.0;  // the lower lid's retractors and orbicularis (OUR CHOICE)

}  // namespace palpebra
