// The neighbours of each particle, found in one of three ways (NeighbourSearch):
//  - lists: Verlet lists, for every particle the particles within support + skin, found
//    through the cell grid when the list is built (4 B an entry: about 500 B a moving
//    particle in 3-D at coefh 1);
//  - cells: no lists; each visit walks the cells around the cell the particle was in at
//    the build (core/cell_walk.hpp), over the particles sorted then, and tests the
//    distance now of those the build marked in a bit mask (one bit per particle of the
//    walk: about 220 B a moving particle in 3-D on full cells, about half on half cells);
//  - walk: the same walk with nothing held but a byte a particle: each visit walks the
//    grid's cells around the particle's cell at the build (half cells by default:
//    core/cell_grid.hpp) and tests the distance now of every particle there, leaving out
//    i itself and a pair of walls as the build would have.
// All stay valid while no particle has moved half the skin since the build (no pair can
// then have come from beyond support + skin to within the support), and all visit the
// same neighbours in the same order (the lists are the cell walk at the build, filtered
// by distance), so results are bitwise the same whichever is used. Between builds the
// particle order is fixed, so each particle always visits its neighbours in that order.
#pragma once

#include "core/cell_grid.hpp"
#include "core/cell_walk.hpp"
#include "core/domain.hpp"
#include "core/neighbour_batch.hpp"
#include "core/parallel.hpp"
#include "core/types.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace df {

template <int D>
class NeighbourList {
 public:
  NeighbourList(const Domain<D>& domain, Real support, Real skin, NeighbourSearch search = NeighbourSearch::Lists)
      : domain_(domain),
        support2_(support * support),
        skin_(skin),
        periodic_(domain.any_periodic()),
        search_(search) {}

  Real skin() const { return skin_; }
  NeighbourSearch search() const { return search_; }
  std::size_t entries() const {
    std::size_t total = 0;
    for (const auto& b : blocks_) total += b.size();
    return total;
  }
  std::size_t builds() const { return builds_; }
  // Splits the particles among the threads by their cost in a pair pass (the candidates
  // of each particle for which busy(i) holds: the others have nothing to compute) into the
  // ranges the pair passes take, until the next build. Before a split the passes share
  // the particles out as they go (a dynamic schedule); either gives the same results.
  template <class Busy>
  void split(Busy&& busy);
  const ThreadRanges& ranges() const { return ranges_; }

  // Builds the lists for positions x, sorted by the grid's last sort_order. Pairs of two
  // particles for which wall(i) is true are left out (two fixed walls exchange nothing).
  template <class Wall>
  void build(const CellGrid<D>& grid, const std::vector<Vec<D>>& x, Wall&& wall);

  // True once some particle has moved 0.4 skin since the last build (half the skin, less
  // a margin for a step's motion); `fixed(i)`: never moves (a wall), not looked at.
  bool stale(const std::vector<Vec<D>>& x) const;
  template <class Fixed>
  bool stale(const std::vector<Vec<D>>& x, Fixed&& fixed) const;

  const std::vector<Vec<D>>& built_at() const { return x_ref_; }

  // True if pred(j) holds for some listed j (within support + skin; no distance test).
  template <class Pred>
  bool any_listed(std::size_t i, Pred&& pred) const {
    if (search_ == NeighbourSearch::Walk) return any_in_walk(i, pred);
    if (search_ == NeighbourSearch::Cells) return any_in_cells(i, pred);
    const std::uint32_t* list = blocks_[i >> kBlockBits].data();
    for (std::uint32_t k = begin(i), end = offset_[i]; k < end; ++k)
      if (pred(static_cast<std::size_t>(list[k]))) return true;
    return false;
  }

  // fn(j, r_ij, r2) for every listed j with |r_ij| < support (nearest image).
  template <class Fn>
  [[gnu::flatten]] void for_each_neighbour(std::size_t i, const std::vector<Vec<D>>& x, Fn&& fn) const {
    if (search_ == NeighbourSearch::Walk) {
      walk_neighbours(i, x, fn);
      return;
    }
    if (search_ == NeighbourSearch::Cells) {
      walk_cells(i, x, fn);
      return;
    }
    const Vec<D> xi = x[i];
    const std::uint32_t* list = blocks_[i >> kBlockBits].data();
    const std::uint32_t end = offset_[i];
    for (std::uint32_t k = begin(i); k < end; ++k) visit_if_near(xi, list[k], x, fn);
  }

  // the same neighbours, in the same order, gathered into b (for a pair loop in batches)
  void gather(std::size_t i, const std::vector<Vec<D>>& x, NeighbourBatch<D>& b) const {
    const Vec<D> xi = x[i];
    const auto offer = [&](std::uint32_t j) {
      Vec<D> r;
      Real r2;
      const bool near = distance(xi, j, x, r, r2);
      b.offer(j, r, r2, near);
    };
    if (search_ == NeighbourSearch::Walk) {
      gather_walk(i, x, b);
      return;
    }
    if (search_ == NeighbourSearch::Cells) {
      b.start(64 * std::size_t{mask_begin_[i + 1] - mask_begin_[i]});  // at most a bit a candidate
      for_each_marked(i, [&](std::uint32_t j) {
        offer(j);
        return false;
      });
      return;
    }
    const std::uint32_t* list = blocks_[i >> kBlockBits].data();
    const std::uint32_t end = offset_[i], first = begin(i);
    b.start(end - first);
    if (periodic_) {
      for (std::uint32_t k = first; k < end; ++k) offer(list[k]);
      return;
    }
    // offer() without the periodic images, on raw pointers and the support in a local:
    // the stores into the batch could otherwise alias this list's members and x's storage,
    // which the compiler would then load again for every candidate
    const Real s2 = support2_;
    const Vec<D>* __restrict xs = x.data();
    std::uint32_t* __restrict jo = b.j.data();
    Real* __restrict r2o = b.r2.data();
    Real* __restrict ro[D];
    for (int a = 0; a < D; ++a) ro[a] = b.r[a].data();
    std::size_t n = 0;
    for (std::uint32_t k = first; k < end; ++k) {
      const std::uint32_t j = list[k];
      const Vec<D> r = xi - xs[j];
      const Real r2 = r.squaredNorm();
      jo[n] = j;
      for (int a = 0; a < D; ++a) ro[a][n] = r[a];
      r2o[n] = r2;
      n += r2 < s2 ? 1u : 0u;
    }
    b.n = n;
  }

 private:
  // r = x_i - x_j (nearest image) and r2; true if j is within the support of xi now: the
  // one test both searches, one pair at a time or in a batch, apply to their candidates
  bool distance(const Vec<D>& xi, std::uint32_t j, const std::vector<Vec<D>>& x, Vec<D>& r, Real& r2) const {
    r = xi - x[j];
    if (periodic_) r = nearest_image(r);
    r2 = r.squaredNorm();
    return r2 < support2_;
  }

  // fn(j, r_ij, r2) if j is within the support of xi now
  template <class Fn>
  void visit_if_near(const Vec<D>& xi, std::uint32_t j, const std::vector<Vec<D>>& x, Fn& fn) const {
    Vec<D> r;
    Real r2;
    if (distance(xi, j, x, r, r2)) fn(static_cast<std::size_t>(j), r, r2);
  }

  // cells: fn(j) for every candidate j whose bit is set in i's mask, in the walk's order
  // (walk_of: the cells around i's cell at the build, particles by index); stops once fn
  // returns true. A candidate is a bit: the q-th particle of the walk is bit q of i's mask.
  template <class Fn>
  bool for_each_marked(std::size_t i, Fn&& fn) const {
    const std::uint64_t* mask = masks_.data() + mask_begin_[i];
    if (mask_begin_[i + 1] == mask_begin_[i]) return false;  // a wall among walls: nothing
    std::uint32_t q = 0;  // bit of the range's first particle
    bool stop = false;
    walk_of(i, [&](std::uint32_t b, std::uint32_t e, const Vec<D>&) {
      const std::uint32_t len = e - b;
      for (std::uint32_t t = 0; t < len && !stop;) {
        const std::uint32_t bit = q + t, off = bit & 63u;
        const std::uint32_t take = std::min<std::uint32_t>(64u - off, len - t);
        std::uint64_t bits = mask[bit >> 6] >> off;
        if (take < 64) bits &= (std::uint64_t{1} << take) - 1;
        while (bits) {
          const std::uint32_t j = b + t + static_cast<std::uint32_t>(__builtin_ctzll(bits));
          bits &= bits - 1;
          if (fn(j)) {
            stop = true;
            break;
          }
        }
        t += take;
      }
      q += len;
    });
    return stop;
  }

  // walk: range(first, end, xi, wall_i) for each range of i's walk (the cells around i's
  // cell at the build, particles by index) that can hold a neighbour: nothing for a wall
  // among walls, and for a wall no range of walls only. The grid is the one of the build,
  // unchanged since (Simulation sorts and builds together).
  template <class Range>
  void walk_ranges(std::size_t i, const std::vector<Vec<D>>& x, Range&& range) const {
    const std::uint8_t ki = kind_[i];
    if (!(ki & kWalks)) return;
    const Vec<D> xi = x[i];
    const bool wall_i = ki & kWall;
    walk_of(i, [&](std::uint32_t first, std::uint32_t end, const Vec<D>&) {
      if (wall_i && others_[end] == others_[first]) return;  // walls only: nothing for a wall
      range(first, end, xi, wall_i);
    });
  }

  // walk: whether candidate j of i's walk is one a list would hold (not i; a wall no wall)
  bool listable(std::uint32_t j, std::size_t i, bool wall_i) const {
    return (j != i) & (!wall_i || (kind_[j] & kWall) == 0);
  }

  // walk: fn(j, r_ij, r2) for every particle j of those ranges within the support of xi
  // now that a list would hold
  template <class Fn>
  void walk_neighbours(std::size_t i, const std::vector<Vec<D>>& x, Fn& fn) const {
    walk_ranges(i, x, [&](std::uint32_t first, std::uint32_t end, const Vec<D>& xi, bool wall_i) {
      for (std::uint32_t j = first; j < end; ++j) {
        Vec<D> r;
        Real r2;
        if (distance(xi, j, x, r, r2) && listable(j, i, wall_i)) fn(static_cast<std::size_t>(j), r, r2);
      }
    });
  }

  // walk: the neighbours into b in two loops: the indices of those near, without a branch
  // (most of the walk is out of reach, so a branch would be mispredicted often), then
  // their r and r2, computed again by the same test (the same bits)
  void gather_walk(std::size_t i, const std::vector<Vec<D>>& x, NeighbourBatch<D>& b) const {
    b.start(0);
    walk_ranges(i, x, [&](std::uint32_t first, std::uint32_t end, const Vec<D>& xi, bool wall_i) {
      b.room(end - first);
      std::uint32_t* out = b.j.data();
      std::size_t n = b.n;
      for (std::uint32_t j = first; j < end; ++j) {
        Vec<D> r;
        Real r2;
        const bool near = distance(xi, j, x, r, r2);
        out[n] = j;
        n += near & listable(j, i, wall_i);
      }
      b.n = n;
    });
    const Vec<D> xi = x[i];
    for (std::size_t k = 0; k < b.n; ++k) {
      Vec<D> r;
      distance(xi, b.j[k], x, r, b.r2[k]);
      for (int a = 0; a < D; ++a) b.r[a][k] = r[a];
    }
  }

  // walk: pred(j) for the particles a list would hold (within support + skin at the build,
  // with the build's periodic shift: the same test, bit for bit); stops once it is true
  template <class Pred>
  bool any_in_walk(std::size_t i, Pred& pred) const {
    const std::uint8_t ki = kind_[i];
    if (!(ki & kWalks)) return false;
    bool found = false;
    walk_of(i, [&](std::uint32_t b, std::uint32_t e, const Vec<D>& shift) {
      if (found || ((ki & kWall) && others_[e] == others_[b])) return;  // a wall lists no wall
      const Vec<D> xi = x_ref_[i] + shift;
      for (std::uint32_t j = b; j < e && !found; ++j) {
        if (!listable(j, i, ki & kWall)) continue;
        found = pred(static_cast<std::size_t>(j)) && (xi - x_ref_[j]).squaredNorm() < reach2_;
      }
    });
    return found;
  }

  // fn(j, q) for each j that i's list holds at the build (within the reach, not i, for a
  // wall not a wall), q its place in i's walk; others[k]: non-walls among the first k
  template <class Wall, class Fn>
  void for_each_listed_at_build(std::size_t i, const std::vector<Vec<D>>& x, Wall& wall,
                                const std::vector<std::uint32_t>& others, const std::vector<std::uint32_t>& nonwall,
                                Fn&& fn) const;

  // the grid's ranges of i's walk at the build (core/cell_walk.hpp)
  template <class Fn>
  void walk_of(std::size_t i, Fn&& fn) const {
    cell_walk(*grid_, build_id_, x_ref_[i], reach2_, fn);
  }

  // cells: the list build's walk at the build's cells, over the marked candidates, each
  // tested against the positions now
  template <class Fn>
  void walk_cells(std::size_t i, const std::vector<Vec<D>>& x, Fn& fn) const {
    const Vec<D> xi = x[i];
    for_each_marked(i, [&](std::uint32_t j) {
      visit_if_near(xi, j, x, fn);
      return false;
    });
  }

  template <class Pred>
  bool any_in_cells(std::size_t i, Pred& pred) const {
    return for_each_marked(i, [&](std::uint32_t j) { return static_cast<bool>(pred(static_cast<std::size_t>(j))); });
  }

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
  static constexpr Real kStale2 = 0.16;  // stale at 0.4 skin: (0.4 skin)^2 / skin^2
  bool periodic_;
  NeighbourSearch search_;
  static constexpr std::uint8_t kWalks = 1, kWall = 2;  // kind_'s bits
  Real reach2_ = 0;                              // (support + skin)^2, the build's reach
  std::vector<std::uint32_t> mask_begin_;        // cells: size n + 1, each particle's first word in masks_
  std::vector<std::uint64_t> masks_;             // cells: one bit per candidate of each particle's walk
  const CellGrid<D>* grid_ = nullptr;            // the grid of the last build
  std::uint64_t build_id_ = 0;                   // the last build's number among all builds
  std::vector<std::uint8_t> kind_;               // walk: kWalks (not a wall among walls), kWall
  std::vector<std::uint32_t> others_;            // walk: non-wall particles among the first k, size n + 1
  std::vector<std::uint32_t> offset_;               // size n: end of each list in its block
  std::vector<std::vector<std::uint32_t>> blocks_;  // the lists, block by block
  std::vector<Vec<D>> x_ref_;  // positions at the last build
  ThreadRanges ranges_;
  std::size_t builds_ = 0;
};

}  // namespace df
