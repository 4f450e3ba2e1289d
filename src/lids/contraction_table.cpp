// Gaze angle -> contraction by linear interpolation (thesis eq. 3.10).
#include "palpebra/lids/contraction_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace palpebra {

Result<void> validate_contraction_table(const ContractionTable& t) {
  std::ostringstream e;
  if (t.pitch_deg.size() != t.contraction.size()) {
    e << "pitch_deg has " << t.pitch_deg.size() << " rows but contraction has " << t.contraction.size();
    return Error{e.str()};
  }
  if (!t.residual_mm.empty() && t.residual_mm.size() != t.pitch_deg.size()) {
    e << "residual_mm has " << t.residual_mm.size() << " rows, expected " << t.pitch_deg.size() << " or none";
    return Error{e.str()};
  }
  if (!(t.k_min <= t.k_max)) return Error{"k_min must not exceed k_max"};
  for (size_t i = 0; i < t.pitch_deg.size(); ++i) {
    if (!std::isfinite(t.pitch_deg[i]) || !std::isfinite(t.contraction[i])) {
      e << "row " << i + 1 << ": pitch_deg and contraction must be finite";
      return Error{e.str()};
    }
    if (i > 0 && !(t.pitch_deg[i] > t.pitch_deg[i - 1])) {
      e << "row " << i + 1 << ": pitch_deg " << t.pitch_deg[i] << " must be greater than the previous row's "
        << t.pitch_deg[i - 1];
      return Error{e.str()};
    }
  }
  return {};
}

double contraction_at(const ContractionTable& t, double theta) {
  const auto& th = t.pitch_deg;
  const auto& k = t.contraction;
  const size_t n = std::min(th.size(), k.size());
  if (n == 0) return 0;
  if (n == 1) return std::clamp(k[0], t.k_min, t.k_max);
  // Segment i covers [θ_i, θ_{i+1}]; outside the table use the end segments.
  size_t i = 0;
  if (theta >= th[n - 1]) i = n - 2;
  else if (theta > th[0]) i = size_t(std::upper_bound(th.begin(), th.begin() + n, theta) - th.begin()) - 1;
  const double s = (theta - th[i]) / (th[i + 1] - th[i]);
  const double value = (1 - s) * k[i] + s * k[i + 1];  // thesis eq. 3.10 (extrapolates for s < 0 or s > 1)
  return std::clamp(value, t.k_min, t.k_max);
}

}  // namespace palpebra
