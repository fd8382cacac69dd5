// The SPH velocity gradient that the rheology uses, on linear fields u = A x + b:
// away from the free surface it must return A.
#include "physics/operators.hpp"
#include "core/cell_grid.hpp"

#include <gtest/gtest.h>

#include <random>

namespace df {
namespace {

template <int D>
double max_gradient_error(double jitter, std::uint32_t seed) {
  const double dp = 0.02;
  const int n = D == 2 ? 30 : 14;
  const double L = n * dp;
  const WendlandC2<D> W(smoothing_length(D, 1.0, dp));
  Domain<D> dom;
  dom.lo = Vec<D>::Constant(-0.1);
  dom.hi = Vec<D>::Constant(L + 0.1);
  CellGrid<D> grid(dom, W.support());

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat<D> A;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) A(a, b) = u(rng);
  Vec<D> b0;
  for (int a = 0; a < D; ++a) b0[a] = u(rng);

  Particles<D> P;
  const int total = static_cast<int>(std::pow(n, D));
  for (int c = 0; c < total; ++c) {
    Vec<D> x;
    int rest = c;
    for (int a = 0; a < D; ++a) {
      x[a] = (rest % n + 0.5) * dp + jitter * dp * u(rng);
      rest /= n;
    }
    P.push_back(x, A * x + b0, 1000.0, 1000.0 * std::pow(dp, D), 0, Phase::Fluid);
  }
  P.resize_derived();
  for (std::size_t i = 0; i < P.size(); ++i) P.inv_rho[i] = 1.0 / P.rho[i];
  std::vector<std::uint32_t> order;
  grid.sort_order(P.x, order);
  P.permute(order);

  double worst = 0;
  int checked = 0;
  const double V = std::pow(dp, D);
  for (std::size_t i = 0; i < P.size(); ++i) {
    bool interior = true;
    for (int a = 0; a < D; ++a) interior = interior && P.x[i][a] > W.support() + dp && P.x[i][a] < L - W.support() - dp;
    if (!interior) continue;
    const VelocityGradient<D> g = velocity_gradient(i, P, grid, W);
    // the operator on u = A x + b is A M exactly, with M the particle's moment matrix
    Mat<D> M = Mat<D>::Zero();
    grid.for_each_neighbour(i, P.x, [&](std::size_t j, const Vec<D>& r, Real r2) {
      M += V * (P.x[j] - P.x[i]) * (W.gradient_factor(std::sqrt(r2)) * r).transpose();
    });
    EXPECT_LT((g.L - A * M).cwiseAbs().maxCoeff(), 1e-10 * A.cwiseAbs().maxCoeff());
    worst = std::max(worst, (g.L - A).cwiseAbs().maxCoeff() / A.cwiseAbs().maxCoeff());
    ++checked;
  }
  EXPECT_GT(checked, 10);
  return worst;
}

// On a lattice the moment matrix is the identity up to the lattice quadrature error
// (< 1 %, KernelTest.LatticeSums), so the gradient of a linear field is its slope to 1 %.
TEST(VelocityGradient, LinearFieldOnLattice2D) { EXPECT_LT(max_gradient_error<2>(0.0, 7), 1e-2); }
TEST(VelocityGradient, LinearFieldOnLattice3D) { EXPECT_LT(max_gradient_error<3>(0.0, 8), 1e-2); }

// Particles displaced by up to 10 % of dp: the uncorrected operator still returns A M
// exactly (checked inside), and M drifts from I with the disorder; the printed error
// is what a kernel-gradient correction would remove (docs/model.md).
TEST(VelocityGradient, LinearFieldOnDisorderedParticles2D) {
  std::printf("2-D, 10 %% disorder: max relative error %.3f\n", max_gradient_error<2>(0.1, 9));
}
TEST(VelocityGradient, LinearFieldOnDisorderedParticles3D) {
  std::printf("3-D, 10 %% disorder: max relative error %.3f\n", max_gradient_error<3>(0.1, 10));
}

}  // namespace
}  // namespace df
