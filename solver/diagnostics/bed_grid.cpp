#include "diagnostics/bed_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace df {

namespace {
constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();
}

template <int D>
BedGrid<D>::BedGrid(const Particles<D>& P, Real dp, Real cell) : dp_(dp), cell_(cell) {
  Real xmin = std::numeric_limits<Real>::max(), xmax = std::numeric_limits<Real>::lowest();
  Real ymin = xmin, ymax = xmax;
  bool any = false;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_sediment(P.phase[i])) continue;
    any = true;
    xmin = std::min(xmin, P.x0[i][0]);
    xmax = std::max(xmax, P.x0[i][0]);
    if constexpr (D == 3) {
      ymin = std::min(ymin, P.x0[i][1]);
      ymax = std::max(ymax, P.x0[i][1]);
    }
  }
  if (!any) return;
  x0_ = xmin - 0.5 * dp;
  nx_ = std::max(1, static_cast<int>(std::ceil((xmax + 0.5 * dp - x0_) / cell)));
  if constexpr (D == 3) {
    y0_ = ymin - 0.5 * dp;
    ny_ = std::max(1, static_cast<int>(std::ceil((ymax + 0.5 * dp - y0_) / cell)));
  }
  const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  base_.assign(n, kNaN);
  initial_.assign(n, kNaN);
  initial_count_.assign(n, 0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_sediment(P.phase[i])) continue;
    const int c = index_of(P.x0[i]);
    const Real z = P.x0[i][D - 1];
    const auto k = static_cast<std::size_t>(c);
    base_[k] = std::isnan(base_[k]) ? z - 0.5 * dp : std::min(base_[k], z - 0.5 * dp);
    initial_[k] = std::isnan(initial_[k]) ? z + 0.5 * dp : std::max(initial_[k], z + 0.5 * dp);
    ++initial_count_[k];
  }
}

template <int D>
int BedGrid<D>::index_of(const Vec<D>& x) const {
  const int i = std::clamp(static_cast<int>(std::floor((x[0] - x0_) / cell_)), 0, nx_ - 1);
  int j = 0;
  if constexpr (D == 3) j = std::clamp(static_cast<int>(std::floor((x[1] - y0_) / cell_)), 0, ny_ - 1);
  return j * nx_ + i;
}

template <int D>
int BedGrid<D>::cell_of(const Vec<D>& x) const {
  if (cells() == 0 || x[0] < x0_ || x[0] >= x0_ + nx_ * cell_) return -1;
  if constexpr (D == 3)
    if (x[1] < y0_ || x[1] >= y0_ + ny_ * cell_) return -1;
  const int k = index_of(x);
  return std::isnan(initial_[static_cast<std::size_t>(k)]) ? -1 : k;
}

template <int D>
Real BedGrid<D>::footprint(int k) const {
  const auto c = static_cast<std::size_t>(k);
  const Real thickness = initial_[c] - base_[c];
  return thickness > 0 ? initial_count_[c] * std::pow(dp_, D) / thickness : 0.0;
}

template <int D>
BedFields BedGrid<D>::current(const Particles<D>& P) const {
  BedFields f;
  if (cells() == 0) return f;
  const std::size_t n = cells();
  f.static_height = base_;
  std::vector<int> moved(n, 0);
  const Real dp2 = dp_ * dp_;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_sediment(P.phase[i])) continue;
    if (P.disp[i].squaredNorm() > dp2) ++moved[static_cast<std::size_t>(index_of(P.x0[i]))];
    if (P.phase[i] != Phase::SedimentStatic) continue;
    const Vec<D>& x = P.x[i];
    if (x[0] < x0_ || x[0] >= x0_ + nx_ * cell_) continue;
    if constexpr (D == 3)
      if (x[1] < y0_ || x[1] >= y0_ + ny_ * cell_) continue;
    const auto k = static_cast<std::size_t>(index_of(x));
    if (std::isnan(base_[k])) continue;
    f.static_height[k] = std::max(f.static_height[k], x[D - 1] + 0.5 * dp_);
  }
  f.erosion_depth.resize(n);
  f.entrained_fraction.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    f.erosion_depth[k] = initial_[k] - f.static_height[k];
    f.entrained_fraction[k] = initial_count_[k] > 0 ? static_cast<Real>(moved[k]) / initial_count_[k] : kNaN;
  }
  return f;
}

template <int D>
std::vector<Real> BedGrid<D>::centre_line(const BedFields& f) const {
  std::vector<Real> out(static_cast<std::size_t>(nx_));
  const int j = ny_ / 2;
  for (int i = 0; i < nx_; ++i)
    out[static_cast<std::size_t>(i)] = f.erosion_depth[static_cast<std::size_t>(j * nx_ + i)];
  return out;
}

template <int D>
std::vector<Real> BedGrid<D>::initial_state() const {
  std::vector<Real> out(base_);
  out.insert(out.end(), initial_.begin(), initial_.end());
  for (int c : initial_count_) out.push_back(static_cast<Real>(c));
  return out;
}

template <int D>
void BedGrid<D>::set_initial_state(const std::vector<Real>& s) {
  const std::size_t n = cells();
  if (s.size() != 3 * n) throw std::runtime_error("the checkpoint's bed grid does not match the case");
  base_.assign(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
  initial_.assign(s.begin() + static_cast<std::ptrdiff_t>(n), s.begin() + static_cast<std::ptrdiff_t>(2 * n));
  for (std::size_t k = 0; k < n; ++k) initial_count_[k] = static_cast<int>(s[2 * n + k]);
}

template <int D>
Real BedGrid<D>::eroded_length(const BedFields& f) const {
  if (cells() == 0) return 0;
  const int j = ny_ / 2;
  int count = 0;
  for (int i = 0; i < nx_; ++i) {
    const auto k = static_cast<std::size_t>(j * nx_ + i);
    if (std::isnan(initial_[k])) continue;
    if (f.erosion_depth[k] > 0.5 * (initial_[k] - base_[k])) ++count;
  }
  return count * cell_;
}

template class BedGrid<2>;
template class BedGrid<3>;

}  // namespace df
