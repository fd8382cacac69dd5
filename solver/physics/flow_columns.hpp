// Columns of the flow: the domain cut along x (and y in 3-D) into columns of a fixed width,
// independent of dp, for the depth-integrated quantities of the model: the flow depth h of
// the pore pressure (physics/pore_pressure_pass.hpp) and the depth-averaged speed of
// Voellmy's resistance (physics/basal_friction.hpp). The sums run in particle order on one
// thread, so they do not depend on the thread count.
#pragma once

#include "core/domain.hpp"
#include "core/particles.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace df {

template <int D>
struct FlowColumns {
  Real w = 1;
  Vec<D> lo = Vec<D>::Zero();
  std::size_t nx = 1, ny = 1;

  FlowColumns(const Domain<D>& domain, Real width) : w(width), lo(domain.lo) {
    nx = static_cast<std::size_t>(std::ceil(domain.length()[0] / w)) + 1;
    if constexpr (D == 3) ny = static_cast<std::size_t>(std::ceil(domain.length()[1] / w)) + 1;
  }
  std::size_t size() const { return nx * ny; }
  std::size_t of(const Vec<D>& x) const {
    const auto clamp = [](Real v, std::size_t n) {
      return static_cast<std::size_t>(std::clamp<Real>(std::floor(v), 0, static_cast<Real>(n - 1)));
    };
    const std::size_t i = clamp((x[0] - lo[0]) / w, nx);
    if constexpr (D == 3) return i + nx * clamp((x[1] - lo[1]) / w, ny);
    return i;
  }
  Real area() const { return D == 3 ? w * w : w; }  // per metre of width in 2-D
};

// The depth-averaged velocity of each column: sum V_i v_i / sum V_i over its moving
// particles for which keep(i) holds (all of them by default; zero in an empty column).
template <int D, class Keep>
void column_mean_velocity(const Particles<D>& P, const FlowColumns<D>& cols, std::vector<Vec<D>>& mean,
                          std::vector<Real>& volume, Keep&& keep) {
  mean.assign(cols.size(), Vec<D>::Zero());
  volume.assign(cols.size(), 0.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!moves(P.phase[i]) || !keep(i)) continue;
    const std::size_t c = cols.of(P.x[i]);
    const Real V = P.mass[i] / P.rho[i];
    mean[c] += V * P.v[i];
    volume[c] += V;
  }
  for (std::size_t c = 0; c < mean.size(); ++c)
    if (volume[c] > 0) mean[c] /= volume[c];
}

template <int D>
void column_mean_velocity(const Particles<D>& P, const FlowColumns<D>& cols, std::vector<Vec<D>>& mean,
                          std::vector<Real>& volume) {
  column_mean_velocity(P, cols, mean, volume, [](std::size_t) { return true; });
}

}  // namespace df
