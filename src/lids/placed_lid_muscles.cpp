// The lid muscles an engine placed, for reports (placed_lid_muscles.hpp).
#include "palpebra/lids/placed_lid_muscles.hpp"

#include "lid_engine_data.hpp"

namespace palpebra {

PlacedLidMuscles EyelidEngine::placed_lid_muscles(Side eye) const {
  const detail::EyeLids& L = data_->eyes[size_t(eye)];
  PlacedLidMuscles m;
  const LidMethodTraits& traits = lid_method_traits(method_);
  if (traits.model == LidModel::linear_muscles) {
    m.upper_linear = L.upper_linear;
    m.lower_linear = L.lower_linear;
  } else if (traits.model == LidModel::eye_muscles) {
    m.levator = L.upper_eye_muscle;
    m.lower_retractor = L.lower_eye_muscle;
  }
  if (traits.closure == LidClosure::sphincter) m.orbicularis = L.orbicularis;
  return m;
}

}  // namespace palpebra
