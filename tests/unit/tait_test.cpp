#include "physics/tait.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace df {
namespace {

TEST(Tait, PressureFormula) {
  const Tait eos(1000.0, 20.0, 7.0);
  EXPECT_DOUBLE_EQ(eos.b(), 20.0 * 20.0 * 1000.0 / 7.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  const double rho = 1013.7;
  EXPECT_NEAR(eos.pressure(rho), eos.b() * (std::pow(rho / 1000.0, 7.0) - 1.0), 1e-9 * eos.b());
  // dp/drho at rho_0 is c0^2
  const double e = 1e-4;
  EXPECT_NEAR((eos.pressure(1000.0 + e) - eos.pressure(1000.0 - e)) / (2 * e), 400.0, 1e-5);
}

TEST(Tait, DensityInvertsPressure) {
  for (double gamma : {7.0, 1.0, 3.5}) {
    const Tait eos(1650.0, 35.0, gamma);
    for (double p : {-500.0, 0.0, 1234.5, 8.0e4})
      EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-7 * (1 + std::abs(p)));
  }
}

}  // namespace
}  // namespace df
