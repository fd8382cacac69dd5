// Wendland C2 smoothing kernel (docs/model.md, "Discretisation").
//   W(q) = a_d (1 - q/2)^4 (2q + 1),  0 <= q = r/h <= 2,
//   a_d  = 7/(4 pi h^2) in 2-D, 21/(16 pi h^3) in 3-D.
#pragma once

#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace df {

template <int D>
class WendlandC2 {
 public:
  static_assert(D == 2 || D == 3, "Wendland C2 is defined here for 2-D and 3-D");

  explicit WendlandC2(Real h) : h_(h), inv_h_(1.0 / h) {
    constexpr Real pi = std::numbers::pi_v<Real>;
    norm_ = D == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
    // dW/dr = a_d * (-5 q (1 - q/2)^3) / h; grad W = dW/dr * r_vec / r = F(r) * r_vec
    grad_factor_ = -5.0 * norm_ * inv_h_ * inv_h_;
  }

  Real h() const { return h_; }
  Real support() const { return 2.0 * h_; }

  // Both forms are branch-free (the support's edge a max, not an if), so that the
  // batched forms below, which call them, are loops the compiler vectorises.
  Real value(Real r) const {
    const Real q = r * inv_h_;
    const Real t = std::max(1.0 - 0.5 * q, 0.0);
    const Real t2 = t * t;
    return norm_ * t2 * t2 * (2.0 * q + 1.0);
  }

  // F such that grad_i W_ij = F * (x_i - x_j). Zero beyond the support (-0.0: the sign
  // of a zero is the one thing the branch-free form leaves to chance).
  Real gradient_factor(Real r) const {
    const Real t = std::max(1.0 - 0.5 * (r * inv_h_), 0.0);
    return grad_factor_ * t * t * t;
  }

  // W[k] = value(sqrt(r2[k])) and F[k] = gradient_factor(sqrt(r2[k])) for k < n
  void values(const Real* __restrict r2, Real* __restrict W, std::size_t n) const {
    for (std::size_t k = 0; k < n; ++k) W[k] = value(std::sqrt(r2[k]));
  }
  void gradient_factors(const Real* __restrict r2, Real* __restrict F, std::size_t n) const {
    for (std::size_t k = 0; k < n; ++k) F[k] = gradient_factor(std::sqrt(r2[k]));
  }

 private:
  Real h_;
  Real inv_h_;
  Real norm_ = 0;
  Real grad_factor_ = 0;
};

// h = coefh * sqrt(dim) * dp (the DualSPHysics convention, docs/model.md).
inline Real smoothing_length(int dim, Real coefh, Real dp) { return coefh * std::sqrt(static_cast<Real>(dim)) * dp; }

}  // namespace df
