// Wendland C2 kernel: normalisation, gradient consistency with the value, and the
// lattice sums the SPH operators rely on, in 2-D and 3-D; the batched forms against the
// one-at-a-time ones.
#include "core/kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace df {
namespace {

template <class Dim>
class KernelTest : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(KernelTest, Dims);

// Integral of W over its support by Simpson's rule in r: exactly 1.
TYPED_TEST(KernelTest, IntegratesToOne) {
  constexpr int D = TypeParam::value;
  const WendlandC2<D> W(0.37);
  const int n = 2000;
  const double b = W.support(), step = b / n;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double r = k * step;
    const double shell = D == 2 ? 2 * std::numbers::pi * r : 4 * std::numbers::pi * r * r;
    const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    sum += w * W.value(r) * shell;
  }
  EXPECT_NEAR(sum * step / 3, 1.0, 1e-10);
}

// gradient_factor(r) * r is dW/dr: compare with a central difference.
TYPED_TEST(KernelTest, GradientIsDerivativeOfValue) {
  constexpr int D = TypeParam::value;
  const WendlandC2<D> W(0.5);
  for (double r = 0.05; r < W.support() - 0.01; r += 0.05) {
    const double e = 1e-6;
    const double numeric = (W.value(r + e) - W.value(r - e)) / (2 * e);
    EXPECT_NEAR(W.gradient_factor(r) * r, numeric, 1e-6 * std::abs(W.value(0)) + 1e-9) << "r = " << r;
  }
  EXPECT_EQ(W.value(W.support()), 0.0);
  EXPECT_EQ(W.gradient_factor(W.support() * 1.01), 0.0);
}

// On a lattice of spacing dp with h = coefh sqrt(D) dp:
//   sum_j V W_ij = 1, sum_j grad W_ij = 0, sum_j V (x_j - x_i) (x) grad_i W_ij = I.
// The sums are quadratures of the continuous identities; at h/dp = sqrt(D) their
// lattice error for this kernel is below 1 % (measured: see the printed values).
TYPED_TEST(KernelTest, LatticeSums) {
  constexpr int D = TypeParam::value;
  const double dp = 0.01;
  const WendlandC2<D> W(smoothing_length(D, 1.0, dp));
  const int reach = static_cast<int>(std::ceil(W.support() / dp)) + 1;
  const double V = std::pow(dp, D);
  double sum = 0, grad_abs = 0;
  Vec<D> grad_sum = Vec<D>::Zero();
  Mat<D> moment = Mat<D>::Zero();
  const Vec<D> xi = Vec<D>::Constant(0.3 * dp);  // off-lattice point: no symmetry help
  int idx[3] = {0, 0, 0};
  const int total = static_cast<int>(std::pow(2 * reach + 1, D));
  for (int c = 0; c < total; ++c) {
    int rest = c;
    for (int a = 0; a < D; ++a) {
      idx[a] = rest % (2 * reach + 1) - reach;
      rest /= 2 * reach + 1;
    }
    Vec<D> xj;
    for (int a = 0; a < D; ++a) xj[a] = idx[a] * dp;
    const Vec<D> r = xi - xj;
    sum += V * W.value(r.norm());
    const Vec<D> g = W.gradient_factor(r.norm()) * r;
    grad_sum += g;
    grad_abs += g.norm();
    moment += V * (xj - xi) * g.transpose();
  }
  const double moment_error = (moment - Mat<D>::Identity()).cwiseAbs().maxCoeff();
  std::printf("%d-D lattice: sum V W = %.6f, |sum grad W| / sum |grad W| = %.2e, max |M - I| = %.2e\n", D, sum,
              grad_sum.norm() / grad_abs, moment_error);
  EXPECT_NEAR(sum, 1.0, 1e-2);
  EXPECT_LT(grad_sum.norm() / grad_abs, 2e-2);  // off-lattice: a quadrature error only
  EXPECT_LT(moment_error, 1e-2);
}

// At a lattice particle the gradient sum vanishes by symmetry, to round-off.
TYPED_TEST(KernelTest, GradientSumVanishesAtALatticeParticle) {
  constexpr int D = TypeParam::value;
  const double dp = 0.01;
  const WendlandC2<D> W(smoothing_length(D, 1.0, dp));
  Vec<D> sum = Vec<D>::Zero();
  double abs_sum = 0;
  const int reach = 4;
  const int side = 2 * reach + 1;
  for (int c = 0; c < static_cast<int>(std::pow(side, D)); ++c) {
    Vec<D> r;
    int rest = c;
    for (int a = 0; a < D; ++a) {
      r[a] = (rest % side - reach) * dp;
      rest /= side;
    }
    const Vec<D> g = W.gradient_factor(r.norm()) * r;
    sum += g;
    abs_sum += g.norm();
  }
  EXPECT_GT(abs_sum, 0);
  EXPECT_LT(sum.norm() / abs_sum, 1e-14);
}

// The batched forms the pair loops use (gradient_factors, values: loops the compiler
// vectorises) give the one-at-a-time values bit for bit, over the support and at its edge.
TYPED_TEST(KernelTest, BatchedValuesAreTheOneAtATimeValues) {
  constexpr int D = TypeParam::value;
  const WendlandC2<D> W(smoothing_length(D, 1.0, 0.013));
  const Real s = W.support();
  std::vector<Real> r2;
  for (int k = 0; k <= 1000; ++k) r2.push_back(s * s * k / 1000.0);  // 0 .. support^2
  r2.push_back(std::nextafter(s * s, 0.0));
  r2.push_back(s * s * 1.01);  // beyond: zero
  std::vector<Real> F(r2.size()), V(r2.size());
  W.gradient_factors(r2.data(), F.data(), r2.size());
  W.values(r2.data(), V.data(), r2.size());
  for (std::size_t k = 0; k < r2.size(); ++k) {
    const Real r = std::sqrt(r2[k]);
    EXPECT_EQ(F[k], W.gradient_factor(r)) << "r2 = " << r2[k];
    EXPECT_EQ(V[k], W.value(r)) << "r2 = " << r2[k];
  }
  EXPECT_EQ(V.back(), 0.0);
  EXPECT_EQ(F.back(), 0.0);
  EXPECT_LT(F[500], 0.0);  // inside: the gradient points to the neighbour
}

TEST(Kernel, SmoothingLengthConvention) {
  EXPECT_DOUBLE_EQ(smoothing_length(2, 1.0, 0.01), std::sqrt(2.0) * 0.01);
  EXPECT_DOUBLE_EQ(smoothing_length(3, 1.2, 0.01), 1.2 * std::sqrt(3.0) * 0.01);
}

}  // namespace
}  // namespace df
