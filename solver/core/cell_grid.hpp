// Cell-linked-list neighbour search.
//
// Cells are at least a search radius wide (`subdivision` 1), or half of it (2), so the
// neighbours of a particle lie in its own cell and the (2k + 1)^D - 1 around it (k the
// subdivision): with half cells the walk covers 2.5 radii along each axis instead of 3,
// (2.5/3)^3 = 0.58 of the particles in 3-D. Particles are kept sorted by cell (the solver
// permutes every state array by `sort_order`), cells ordered along a Morton (Z-order)
// curve so that particles close in space are close in memory, which matters for large
// 3-D runs. A cell is a contiguous index range. Each particle visits its neighbours in a
// fixed order (cells in lexicographic order, particles by index), which makes every
// gather independent of the thread count.
#pragma once

#include "core/domain.hpp"
#include "core/types.hpp"

#include <array>
#include <type_traits>
#include <cstdint>
#include <vector>

namespace df {

template <int D>
class CellGrid {
 public:
  // Throws std::invalid_argument if a periodic axis holds fewer than 2k + 1 cells (three
  // supports, or two and a half with half cells).
  CellGrid(const Domain<D>& domain, Real support, int subdivision = 1);

  const Domain<D>& domain() const { return domain_; }
  Real support() const { return support_; }
  int subdivision() const { return k_; }
  const std::array<int, D>& cells() const { return n_; }
  std::size_t cell_count() const { return rank_.size(); }

  // Stable counting sort of the particles by cell: order[k] is the particle that goes
  // to position k. Also prepares the cell ranges for the sorted arrays.
  void sort_order(const std::vector<Vec<D>>& x, std::vector<std::uint32_t>& order);

  // Calls fn(j, r_ij, r2) for every j != i with |r_ij| < support, where r_ij = x_i - x_j
  // (nearest periodic image). x must be sorted by the last sort_order().
  template <class Fn>
  [[gnu::flatten]] void for_each_neighbour(std::size_t i, const std::vector<Vec<D>>& x, Fn&& fn) const;

  // fn(begin, end, shift) for the index range of each cell around cell ci (ci's own
  // included), empty cells too, with the periodic image shift to add to a position in ci:
  // the one walk over the (2k + 1)^D cells, which for_each_neighbour runs on. Rows along
  // x, the rows in lexicographic order of their offsets along y (fastest), then z.
  // fn may also take the cell's offsets from ci: fn(begin, end, shift, offsets).
  template <class Fn>
  void for_each_neighbour_range(const std::array<int, D>& ci, Fn&& fn) const;

  // gap2[a][o + k]: the square of the distance along axis a from p (in cell ci) to the
  // nearest face of the cell at offset o, o in -k..k (0 for o = 0): a cell of the walk
  // whose sum over the axes is a support squared or more holds no particle within the
  // support of p (one clamped into an edge cell from outside is only further away)
  void face_gaps(const Vec<D>& p, const std::array<int, D>& ci, std::array<std::array<Real, 5>, D>& gap2) const {
    for (int a = 0; a < D; ++a) {
      const Real w = 1 / inv_size_[a];
      Real f = (p[a] - domain_.lo[a]) * inv_size_[a] - ci[static_cast<std::size_t>(a)];  // place in the cell, 0..1
      f = f < 0 ? 0 : (f > 1 ? 1 : f);
      auto& g = gap2[static_cast<std::size_t>(a)];
      for (int o = -k_; o <= k_; ++o) {
        const Real gap = o > 0 ? (o - f) * w : (o < 0 ? (f - o - 1) * w : 0);
        g[static_cast<std::size_t>(o + k_)] = gap * gap;
      }
    }
  }

  std::array<int, D> cell_of(const Vec<D>& p) const {
    std::array<int, D> c{};
    for (int a = 0; a < D; ++a) {
      int k = static_cast<int>((p[a] - domain_.lo[a]) * inv_size_[a]);
      c[a] = k < 0 ? 0 : (k >= n_[a] ? n_[a] - 1 : k);
    }
    return c;
  }

 private:
  std::size_t linear(const std::array<int, D>& c) const {
    std::size_t idx = 0;
    for (int a = D - 1; a >= 0; --a) idx = idx * static_cast<std::size_t>(n_[a]) + static_cast<std::size_t>(c[a]);
    return idx;
  }

  // xi is the particle's position shifted to the image of the range's cells
  template <class Fn>
  void visit_range(std::size_t i, const Vec<D>& xi, const std::vector<Vec<D>>& x, std::size_t begin, std::size_t end,
                   Fn& fn) const {
    for (std::size_t j = begin; j < end; ++j) {
      const Vec<D> r = xi - x[j];
      const Real r2 = r.squaredNorm();
      if (r2 < support2_ && j != i) fn(j, r, r2);
    }
  }

  Domain<D> domain_;
  Real support_;
  Real support2_;
  int k_;  // cells per support along each axis: 1, or 2 (half cells)
  std::array<int, D> n_{};
  Vec<D> inv_size_;
  std::vector<std::uint32_t> rank_;        // position of each cell (linear index) on the Morton curve
  std::vector<std::uint32_t> cell_start_;  // by rank, size cells+1: ranges in the sorted order
  std::vector<std::uint32_t> key_;         // scratch: rank of each particle's cell
  std::vector<std::uint32_t> cursor_;      // scratch for the counting sort
};

template <int D>
template <class Fn>
void CellGrid<D>::for_each_neighbour_range(const std::array<int, D>& ci, Fn&& fn) const {
  std::array<int, D> off;  // the row's offsets along axes 1..D-1 (an odometer, axis 1 fastest)
  off.fill(-k_);
  const Real L0 = domain_.hi[0] - domain_.lo[0];
  for (;;) {
    std::array<int, D> c = ci;
    Vec<D> shift = Vec<D>::Zero();
    bool skip = false;
    for (int a = 1; a < D; ++a) {
      int k = ci[a] + off[a];
      if (k < 0 || k >= n_[a]) {
        if (!domain_.periodic[a]) {
          skip = true;
          break;
        }
        const Real L = domain_.hi[a] - domain_.lo[a];
        shift[a] = k < 0 ? L : -L;
        k = k < 0 ? k + n_[a] : k - n_[a];
      }
      c[a] = k;
    }
    if (!skip) {
      for (int o = -k_; o <= k_; ++o) {
        int k = ci[0] + o;
        Vec<D> s = shift;
        if (k < 0 || k >= n_[0]) {
          if (!domain_.periodic[0]) continue;
          s[0] = k < 0 ? L0 : -L0;
          k = k < 0 ? k + n_[0] : k - n_[0];
        }
        c[0] = k;
        const std::uint32_t r = rank_[linear(c)];
        if constexpr (std::is_invocable_v<Fn&, std::uint32_t, std::uint32_t, const Vec<D>&>) {
          fn(cell_start_[r], cell_start_[r + 1], s);
        } else {  // fn(begin, end, shift, offsets): the cell's offsets from ci too
          std::array<int, D> offsets = off;
          offsets[0] = o;
          fn(cell_start_[r], cell_start_[r + 1], s, offsets);
        }
      }
    }
    int a = 1;
    for (; a < D; ++a) {
      if (++off[a] <= k_) break;
      off[a] = -k_;
    }
    if (a >= D) return;
  }
}

template <int D>
template <class Fn>
void CellGrid<D>::for_each_neighbour(std::size_t i, const std::vector<Vec<D>>& x, Fn&& fn) const {
  const Vec<D>& xi = x[i];
  for_each_neighbour_range(cell_of(xi), [&](std::uint32_t begin, std::uint32_t end, const Vec<D>& shift) {
    visit_range(i, Vec<D>(xi + shift), x, begin, end, fn);
  });
}

}  // namespace df
