// Template bodies of NeighbourList that need the parallel helpers.
#pragma once

#include "core/neighbour_list.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <atomic>

namespace df {

// One scan of the cells, block by block of consecutive particles, each particle gathering
// its own into its block's array (which keeps its capacity from the last build, so a
// build seldom allocates, and holds at most 1/8 spare): each list is in the order of the
// cell walk whatever the thread count, and the lists are held once. A wall particle whose
// cells hold nothing but walls lists nothing and tests nothing (most of a long flume's
// floor, whose walk was a third of a 3-D run's time): a count of the non-wall particles
// before each index tells, range by range.
template <int D>
template <class Wall>
void NeighbourList<D>::build(const CellGrid<D>& grid, const std::vector<Vec<D>>& x, Wall&& wall) {
  const std::size_t n = x.size();
  std::vector<std::uint32_t> others(n + 1);  // others[k]: non-wall particles among the first k
  others[0] = 0;
  for (std::size_t i = 0; i < n; ++i) others[i + 1] = others[i] + (wall(i) ? 0u : 1u);
  const auto only_walls_around = [&](std::size_t i) {
    std::uint32_t count = 0;
    grid.for_each_neighbour_range(grid.cell_of(x[i]),
                                  [&](std::uint32_t b, std::uint32_t e, const Vec<D>&) { count += others[e] - others[b]; });
    return count == 0;
  };
  x_ref_ = x;
  ++builds_;
  ranges_ = ThreadRanges{};  // split again by split()
  {  // the walk of the grid (core/cell_walk.hpp): the lists' build, or each visit without lists
    static std::atomic<std::uint64_t> builds_of_all{0};
    grid_ = &grid;
    build_id_ = ++builds_of_all;
    reach2_ = grid.support() * grid.support();
  }
  if (search_ == NeighbourSearch::Walk) {  // nothing but a byte a particle
    kind_.resize(n);
    for_each_particle(n, [&](std::size_t i) {
      const bool wall_i = wall(i);
      kind_[i] = static_cast<std::uint8_t>((wall_i ? kWall : 0) | (!wall_i || !only_walls_around(i) ? kWalks : 0));
    });
    others_.swap(others);  // a wall's visit skips the cells that hold only walls
    return;
  }
  std::vector<std::uint32_t> nonwall;  // the non-wall particles, by index: what a wall's walk tests
  nonwall.reserve(others[n]);
  for (std::size_t i = 0; i < n; ++i)
    if (others[i + 1] != others[i]) nonwall.push_back(static_cast<std::uint32_t>(i));
  if (search_ == NeighbourSearch::Cells) {  // a bit for each particle of the walk that a list would hold
    mask_begin_.resize(n + 1);
    std::vector<std::uint32_t>& words = mask_begin_;  // first the word count of each particle
    for_each_particle(n, [&](std::size_t i) {
      std::uint32_t length = 0;
      if (!wall(i) || !only_walls_around(i)) walk_of(i, [&](std::uint32_t b, std::uint32_t e, const Vec<D>&) { length += e - b; });
      words[i + 1] = (length + 63) / 64;
    });
    words[0] = 0;
    for (std::size_t i = 0; i < n; ++i) words[i + 1] += words[i];  // now where each begins
    masks_.assign(mask_begin_[n], 0);
    masks_.shrink_to_fit();
    for_each_particle(n, [&](std::size_t i) {
      if (mask_begin_[i + 1] == mask_begin_[i]) return;
      std::uint64_t* mask = masks_.data() + mask_begin_[i];
      for_each_listed_at_build(i, x, wall, others, nonwall,
                               [&](std::uint32_t, std::uint32_t q) { mask[q >> 6] |= std::uint64_t{1} << (q & 63u); });
    });
    return;
  }
  constexpr std::size_t block = std::size_t{1} << kBlockBits;
  const std::size_t nblocks = (n + block - 1) / block;
  offset_.resize(n);
  blocks_.resize(nblocks);
  for_each_block_balanced(nblocks, [&](std::size_t b) {
    std::vector<std::uint32_t>& list = blocks_[b];
    list.clear();
    const std::size_t end = std::min(n, (b + 1) * block);
    for (std::size_t i = b * block; i < end; ++i) {
      for_each_listed_at_build(i, x, wall, others, nonwall, [&](std::uint32_t j, std::uint32_t) { list.push_back(j); });
      offset_[i] = static_cast<std::uint32_t>(list.size());  // 2^10 lists: far below 2^32
    }
    // a block that outgrew its array doubled it: give back what is more than 1/8 spare
    if (list.capacity() > list.size() + list.size() / 8 + 1024) list.shrink_to_fit();
  });
}

// The grid's walk around i at the build less the cells out of reach (core/cell_walk.hpp;
// CellGrid::for_each_neighbour's test on what is left): the same entries in the same
// order as a visit of all the cells. A wall lists no wall, so it tests only the non-walls
// of each range, by index (the same entries, in the same order): a wall among walls tests
// nothing (most of a long flume's floor), and one under the flow not its neighbour walls.
template <int D>
template <class Wall, class Fn>
void NeighbourList<D>::for_each_listed_at_build(std::size_t i, const std::vector<Vec<D>>& x, Wall& wall,
                                                const std::vector<std::uint32_t>& others,
                                                const std::vector<std::uint32_t>& nonwall, Fn&& fn) const {
  const bool wall_i = wall(i);
  std::uint32_t q = 0;  // place in the walk of the range's first particle
  walk_of(i, [&](std::uint32_t first, std::uint32_t last, const Vec<D>& shift) {
    const Vec<D> xi = x[i] + shift;
    if (wall_i) {
      for (std::uint32_t k = others[first]; k < others[last]; ++k) {
        const std::uint32_t j = nonwall[k];
        if ((xi - x[j]).squaredNorm() < reach2_) fn(j, q + (j - first));
      }
    } else {
      for (std::uint32_t j = first; j < last; ++j)
        if (j != i && (xi - x[j]).squaredNorm() < reach2_) fn(j, q + (j - first));
    }
    q += last - first;
  });
}

template <int D>
template <class Busy>
void NeighbourList<D>::split(Busy&& busy) {
  const std::size_t n = x_ref_.size();
  // a busy particle's share of a pair pass: its candidates, and as much as 8 of them for
  // what it does once; one that is not busy costs about as much as one candidate
  const auto candidates = [&](std::size_t i) -> double {
    switch (search_) {
      case NeighbourSearch::Lists: return offset_[i] - begin(i);
      case NeighbourSearch::Cells: return 64.0 * (mask_begin_[i + 1] - mask_begin_[i]);
      case NeighbourSearch::Walk: return kind_[i] & kWalks ? 64.0 : 0.0;
    }
    return 0.0;
  };
  ranges_.balance(n, max_threads(), [&](std::size_t i) { return busy(i) ? 8.0 + candidates(i) : 1.0; });
}

template <int D>
bool NeighbourList<D>::stale(const std::vector<Vec<D>>& x) const {
  return stale(x, [](std::size_t) { return false; });
}

// half the skin, less a margin for the motion within the next step (the symplectic
// corrector sees positions half a step on): 0.4 skin
template <int D>
template <class Fixed>
bool NeighbourList<D>::stale(const std::vector<Vec<D>>& x, Fixed&& fixed) const {
  if (x.size() != x_ref_.size()) return true;
  const Real moved2 = reduce_max<Real>(x.size(), 0.0, [&](std::size_t i) {
    return fixed(i) ? 0.0 : domain_.min_image(x[i], x_ref_[i]).squaredNorm();
  });
  return moved2 >= kStale2 * skin_ * skin_;
}

}  // namespace df
