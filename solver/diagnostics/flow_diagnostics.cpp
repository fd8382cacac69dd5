#include "diagnostics/flow_diagnostics.hpp"

#include "core/format.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace df {

std::string gauge_name(const char* prefix, Real x) { return std::string(prefix) + '_' + format_number(x); }

template <int D>
DiagnosticsView flow_diagnostics(const DiagnosticsConfig& cfg, const Particles<D>& P, const NeighbourList<D>& nlist,
                                 const std::vector<Material>& mats, const Vec<D>& gravity, Real dp,
                                 std::size_t removed, std::uint64_t held) {
  const int min_neighbours = cfg.front_min_neighbours;
  const std::size_t n = P.size();
  const auto flowing = [&](std::size_t i) { return moves(P.phase[i]); };
  const Real g_normal = std::abs(gravity[D - 1]);  // bed-aligned: the last axis is the bed normal

  const Real kinetic = reduce_sum<Real>(
      n, 0.0, [&](std::size_t i) { return flowing(i) ? 0.5 * P.mass[i] * P.v[i].squaredNorm() : 0.0; });
  const Real vmax = reduce_max<Real>(n, 0.0, [&](std::size_t i) { return flowing(i) ? P.v[i].norm() : 0.0; });
  const Real lowest = std::numeric_limits<Real>::lowest();
  const Real front = reduce_max<Real>(n, lowest, [&](std::size_t i) {
    if (!flowing(i)) return lowest;
    int count = 0;
    nlist.for_each_neighbour(i, P.x, [&](std::size_t j, const Vec<D>&, Real) { count += flowing(j); });
    return count >= min_neighbours ? P.x[i][0] : lowest;
  });
  const std::size_t n_flowing = reduce_sum<std::size_t>(n, 0, [&](std::size_t i) { return std::size_t{flowing(i)}; });
  const std::size_t n_mobile =
      reduce_sum<std::size_t>(n, 0, [&](std::size_t i) { return std::size_t{P.phase[i] == Phase::SedimentMobile}; });
  // entrained: bed sediment displaced more than one spacing from where it lay
  const Real dp2 = dp * dp;
  const Real entrained = reduce_sum<Real>(n, 0.0, [&](std::size_t i) {
    if (!is_sediment(P.phase[i]) || P.disp[i].squaredNorm() <= dp2) return 0.0;
    return P.mass[i] / mats[P.material[i]].eos.rho0();
  });
  const Real max_sediment_disp =
      reduce_max<Real>(n, 0.0, [&](std::size_t i) { return is_sediment(P.phase[i]) ? P.disp[i].norm() : 0.0; });

  DiagnosticsView d;
  auto add = [&](const char* name, Real v) {
    d.names.emplace_back(name);
    d.values.push_back(v);
  };
  add("particles", static_cast<Real>(n));
  add("flowing", static_cast<Real>(n_flowing));
  add("mobile_sediment", static_cast<Real>(n_mobile));
  add("removed", static_cast<Real>(removed));
  add("held_at_walls", static_cast<Real>(held));
  add("kinetic_energy", kinetic);
  add("max_speed", vmax);
  add("front_x", front == lowest ? std::numeric_limits<Real>::quiet_NaN() : front);
  add("entrained_volume", entrained);
  add("max_sediment_displacement", max_sediment_disp);

  // the gauges' window along x, and across the channel centre in 3-D (front_h_x's too)
  const Real w = cfg.gauge_width > 0 ? cfg.gauge_width : 4 * dp;
  const Real band = cfg.centre_half_width > 0 ? cfg.centre_half_width : 4 * dp;
  for (const Real xg : cfg.gauges) {
    const auto in_window = [&](const Vec<D>& x) {
      if (std::abs(x[0] - xg) >= 0.5 * w) return false;
      if constexpr (D == 3) return std::abs(x[1] - cfg.centre_y) < band;
      return true;
    };
    const Real area = D == 3 ? w * 2 * band : w;
    // the flowing particles in the window, in particle order (the sums below then do not
    // depend on the thread count)
    std::vector<std::size_t> window;
    for (std::size_t i = 0; i < n; ++i)
      if (flowing(i) && in_window(P.x[i])) window.push_back(i);
    // the thickness, its volume per area; the basal normal stress, the bed-normal weight of
    // the flow over the window per bed area (what the flume's load cells read of a flow
    // nearly parallel to the bed)
    Real volume = 0, sigma = 0;
    for (const std::size_t i : window) {
      volume += P.mass[i] / P.rho[i];
      sigma += P.mass[i] * g_normal / area;
    }
    // the basal pore pressure, sigma less the effective stress at the bed: the particles'
    // effective pressure sigma'_j (where the pore pressure evolves; else (1 - lambda_j) w_j)
    // against the weight above them w_j (the rows above and half their own: the total
    // stress at their centre), fitted by a line sigma' = a + b w over the window and
    // taken at w = sigma. A drained or constant-ratio column (sigma' proportional to w)
    // and a self-regulated one (sigma' the same at every depth) both come out exact; a
    // window one row deep takes its mean sigma'. Both are smooth: the particles' own
    // pressure, with its acoustic noise of several kPa, is not used.
    Real sw = 0, sww = 0, ss = 0, sws = 0;
    for (const std::size_t j : window) {
      const Real z = P.x[j][D - 1];
      Real above = 0;
      for (const std::size_t k : window)
        above += P.mass[k] * g_normal * std::clamp<Real>((P.x[k][D - 1] - z) / dp + 0.5, 0.0, 1.0);
      above /= area;
      const Real lambda_j = P.lambda.empty() ? 0.0 : P.lambda[j];  // none without a viscoplastic material
      const Real effective = mats[P.material[j]].pore ? P.sigma_eff[j] : (1.0 - lambda_j) * above;
      sw += above;
      sww += above * above;
      ss += effective;
      sws += above * effective;
    }
    Real pbed = 0;
    if (!window.empty()) {
      const Real count = static_cast<Real>(window.size());
      const Real w_mean = sw / count, s_mean = ss / count;
      const Real var = sww / count - w_mean * w_mean, cov = sws / count - w_mean * s_mean;
      // one row's weight, rho g dp: a window two rows deep has var = row^2/4
      const Real row = g_normal * P.mass[window.front()] / std::pow(dp, D - 1);
      const Real slope = var > 0.05 * row * row ? cov / var : 0.0;
      const Real at_bed = s_mean + slope * (sigma - w_mean);
      pbed = sigma - std::clamp<Real>(at_bed, 0.0, sigma);
    }
    add(gauge_name("h", xg).c_str(), volume / area);
    add(gauge_name("sigma", xg).c_str(), sigma);
    add(gauge_name("pbed", xg).c_str(), pbed);
  }
  // reaches: the flowing volume upstream of each section (m^3; m^2 per metre in 2-D), in
  // particle order for each, so the sums do not depend on the thread count
  for (const Real xr : cfg.reaches) {
    Real volume = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (flowing(i) && P.x[i][0] < xr) volume += P.mass[i] / P.rho[i];
    add(gauge_name("volume_behind", xr).c_str(), volume);
  }
  // front_h_x: the furthest flowing particle with at least front_depth of flow (volume per
  // area) over the gauge window behind it, (x - gauge_width, x], in 3-D within the centre
  // band: the front by the flow's thickness, which a tip of a few particles does not move
  // (front_x counts particles, so what it sees of a thin tip grows as dp falls). Serial,
  // over the particles sorted by x: it does not depend on the thread count.
  if (cfg.front_depth > 0) {
    const Real need = cfg.front_depth * (D == 3 ? w * 2 * band : w);
    std::vector<std::pair<Real, Real>> xv;  // (x, V) of the flowing particles in the band
    for (std::size_t i = 0; i < n; ++i) {
      if (!flowing(i)) continue;
      if constexpr (D == 3)
        if (std::abs(P.x[i][1] - cfg.centre_y) >= band) continue;
      xv.emplace_back(P.x[i][0], P.mass[i] / P.rho[i]);
    }
    std::sort(xv.begin(), xv.end());
    Real front_h = std::numeric_limits<Real>::quiet_NaN(), volume = 0;
    std::size_t tail = 0;
    for (std::size_t k = 0; k < xv.size(); ++k) {
      volume += xv[k].second;
      while (xv[tail].first <= xv[k].first - w) volume -= xv[tail++].second;
      if (volume >= need) front_h = xv[k].first;
    }
    add("front_h_x", front_h);
  }
  return d;
}

template DiagnosticsView flow_diagnostics<2>(const DiagnosticsConfig&, const Particles<2>&, const NeighbourList<2>&,
                                             const std::vector<Material>&, const Vec<2>&, Real, std::size_t, std::uint64_t);
template DiagnosticsView flow_diagnostics<3>(const DiagnosticsConfig&, const Particles<3>&, const NeighbourList<3>&,
                                             const std::vector<Material>&, const Vec<3>&, Real, std::size_t, std::uint64_t);

}  // namespace df
