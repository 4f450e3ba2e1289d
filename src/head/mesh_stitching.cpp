// Strips of triangles between rings: equal counts, and a general zipper
// (the greedy shortest-diagonal rule of Fuchs, Kedem & Uselton 1977, "Optimal
// surface reconstruction from planar contours", in its common greedy form).
#include "mesh_stitching.hpp"

#include <limits>

namespace palpebra::detail {

void join_rings(std::span<const Vec3> P, std::span<const uint32_t> a, std::span<const uint32_t> b,
                std::vector<Triangle>& out) {
  const size_t n = a.size();
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    const uint32_t a0 = a[i], a1 = a[j], b1 = b[j], b0 = b[i];
    // Diagonal a0-b1 or a1-b0, whichever is shorter.
    if ((P[a0] - P[b1]).squaredNorm() <= (P[a1] - P[b0]).squaredNorm()) {
      out.push_back({a0, a1, b1});
      out.push_back({a0, b1, b0});
    } else {
      out.push_back({a0, a1, b0});
      out.push_back({a1, b1, b0});
    }
  }
}

void zipper_loops(std::span<const Vec3> P, std::span<const uint32_t> outer, std::span<const uint32_t> inner,
                  std::vector<Triangle>& out) {
  const size_t na = outer.size(), nb = inner.size();
  size_t k0 = 0;
  float best = std::numeric_limits<float>::infinity();
  for (size_t k = 0; k < nb; ++k) {
    const float d = (P[inner[k]] - P[outer[0]]).squaredNorm();
    if (d < best) best = d, k0 = k;
  }
  auto A = [&](size_t i) { return outer[i % na]; };
  auto B = [&](size_t k) { return inner[(k0 + k) % nb]; };
  size_t i = 0, k = 0;
  while (i < na || k < nb) {
    bool advance_outer;
    if (i == na) advance_outer = false;
    else if (k == nb) advance_outer = true;
    else advance_outer = (P[A(i + 1)] - P[B(k)]).squaredNorm() <= (P[A(i)] - P[B(k + 1)]).squaredNorm();
    if (advance_outer) {
      out.push_back({A(i), A(i + 1), B(k)});
      ++i;
    } else {
      out.push_back({A(i), B(k + 1), B(k)});
      ++k;
    }
  }
}

}  // namespace palpebra::detail
