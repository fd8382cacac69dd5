// Verlet neighbour lists: for every particle, the particles within support + skin,
// found through the cell grid when the list is built. The list stays valid while no
// particle has moved half the skin since the build (no pair can then have come from
// beyond support + skin to within the support). Between builds the particle order is
// fixed, so each particle always visits its neighbours in the same order.
#pragma once

#include "core/cell_grid.hpp"
#include "core/domain.hpp"
#include "core/types.hpp"

#include <cstdint>
#include <vector>

namespace df {

template <int D>
class NeighbourList {
 public:
  NeighbourList(const Domain<D>& domain, Real support, Real skin)
      : domain_(domain), support2_(support * support), skin_(skin), periodic_(domain.any_periodic()) {}

  Real skin() const { return skin_; }
  std::size_t entries() const {
    std::size_t total = 0;
    for (const auto& b : blocks_) total += b.size();
    return total;
  }
  std::size_t builds() const { return builds_; }

  // Builds the lists for positions x, sorted by the grid's last sort_order. Pairs of two
  // particles for which wall(i) is true are left out (two fixed walls exchange nothing).
  template <class Wall>
  void build(const CellGrid<D>& grid, const std::vector<Vec<D>>& x, Wall&& wall);

  // True once some particle has moved 0.4 skin or more since the last build (half the
  // skin, less a margin for the motion within one step).
  bool stale(const std::vector<Vec<D>>& x) const;

  const std::vector<Vec<D>>& built_at() const { return x_ref_; }

  // True if pred(j) holds for some listed j (within support + skin; no distance test).
  template <class Pred>
  bool any_listed(std::size_t i, Pred&& pred) const {
    const std::uint32_t* list = blocks_[i >> kBlockBits].data();
    for (std::uint32_t k = begin(i), end = offset_[i]; k < end; ++k)
      if (pred(static_cast<std::size_t>(list[k]))) return true;
    return false;
  }

  // fn(j, r_ij, r2) for every listed j with |r_ij| < support (nearest image).
  template <class Fn>
  [[gnu::flatten]] void for_each_neighbour(std::size_t i, const std::vector<Vec<D>>& x, Fn&& fn) const {
    const Vec<D> xi = x[i];
    const std::uint32_t* list = blocks_[i >> kBlockBits].data();
    const std::uint32_t end = offset_[i];
    for (std::uint32_t k = begin(i); k < end; ++k) {
      const std::uint32_t j = list[k];
      Vec<D> r = xi - x[j];
      if (periodic_) r = nearest_image(r);
      const Real r2 = r.squaredNorm();
      if (r2 < support2_) fn(static_cast<std::size_t>(j), r, r2);
    }
  }

 private:
  // The lists are held in blocks of 2^kBlockBits consecutive particles, each block's
  // lists one after the other in its own array: a build writes each block in one scan
  // (no count scan before it, no copy after it), and a particle's list is in the order of
  // its cell walk whatever the thread count. offset_[i] is where i's list ends in its
  // block; it begins where i - 1's ends, or at 0 for a block's first particle.
  static constexpr unsigned kBlockBits = 10;
  std::uint32_t begin(std::size_t i) const {
    return (i & ((std::size_t{1} << kBlockBits) - 1)) == 0 ? 0 : offset_[i - 1];
  }

  Vec<D> nearest_image(Vec<D> r) const {
    for (int a = 0; a < D; ++a) {
      if (!domain_.periodic[static_cast<std::size_t>(a)]) continue;
      const Real L = domain_.hi[a] - domain_.lo[a];
      if (r[a] > 0.5 * L)
        r[a] -= L;
      else if (r[a] < -0.5 * L)
        r[a] += L;
    }
    return r;
  }

  Domain<D> domain_;
  Real support2_;
  Real skin_;
  bool periodic_;
  std::vector<std::uint32_t> offset_;               // size n: end of each list in its block
  std::vector<std::vector<std::uint32_t>> blocks_;  // the lists, block by block
  std::vector<Vec<D>> x_ref_;  // positions at the last build
  std::size_t builds_ = 0;
};

}  // namespace df
