// A particle's neighbours within the support, gathered in visit order into arrays, so
// that what every pair needs first (the kernel's gradient factor, with its square root)
// is computed in one loop the compiler vectorises, and the distance test takes no branch.
// NeighbourList::gather fills it; the pair loops then read it in order, so each pair's
// arithmetic and each sum's order are those of a visit one pair at a time.
#pragma once

#include "core/kernel.hpp"
#include "core/types.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace df {

template <int D>
struct NeighbourBatch {
  std::vector<std::uint32_t> j;
  std::vector<Real> r[D];  // x_i - x_j (nearest image), by component
  std::vector<Real> r2;   // |r|^2 < support^2
  std::vector<Real> F;    // grad_i W_ij = F r (gradient_factors)
  std::vector<Real> W;    // W_ij (values)
  std::size_t n = 0;

  // room for `candidates` entries, none held
  void start(std::size_t candidates) {
    n = 0;
    if (j.size() >= candidates) return;
    const std::size_t m = candidates + candidates / 2 + 16;
    j.resize(m);
    for (int a = 0; a < D; ++a) r[a].resize(m);
    r2.resize(m);
    F.resize(m);
    W.resize(m);
  }
  // room for `extra` entries after the n held (the plain walk, which learns its count of
  // candidates range by range)
  void room(std::size_t extra) {
    if (n + extra <= j.size()) return;
    const std::size_t keep = n;
    start(n + extra);
    n = keep;
  }
  // the candidate is written in any case and kept if `near` (no branch)
  void offer(std::uint32_t jj, const Vec<D>& rr, Real rr2, bool near) {
    j[n] = jj;
    for (int a = 0; a < D; ++a) r[a][n] = rr[a];
    r2[n] = rr2;
    n += near ? 1u : 0u;
  }
  void gradient_factors(const WendlandC2<D>& kernel) { kernel.gradient_factors(r2.data(), F.data(), n); }
  void values(const WendlandC2<D>& kernel) { kernel.values(r2.data(), W.data(), n); }
};

// A neighbour search that gathers batches (NeighbourList; a CellGrid does not): the
// operators take the batched path for it, the one-pair visit otherwise.
template <class Neighbours, int D>
concept GathersBatches = requires(const Neighbours& n, std::size_t i, const std::vector<Vec<D>>& x,
                                  NeighbourBatch<D>& b) { n.gather(i, x, b); };

}  // namespace df
