// Template bodies of NeighbourList that need the parallel helpers.
#pragma once

#include "core/neighbour_list.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace df {

// Two scans of the cells, each particle gathering its own: the first counts what each
// particle lists (the offsets follow), the second writes each list into its place. The
// lists are held once, with no build buffers beside them (twice the cell walk of a
// buffered build, on builds that come every few tens of steps), and each list is in the
// order of the cell walk whatever the thread count. A wall particle whose cells hold
// nothing but walls lists nothing and walks nothing (most of a long flume's floor, whose
// walk was a third of a 3-D run's time): a count of the non-wall particles before each
// index tells, range by range.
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
                                  [&](std::uint32_t b, std::uint32_t e) { count += others[e] - others[b]; });
    return count == 0;
  };
  const auto skip = [&](std::size_t i, std::size_t j) { return wall(i) && wall(j); };
  offset_.resize(n + 1);
  offset_[0] = 0;
  for_each_particle_balanced(n, [&](std::size_t i) {
    std::uint32_t c = 0;
    if (!wall(i) || !only_walls_around(i))
      grid.for_each_neighbour(i, x, [&](std::size_t j, const Vec<D>&, Real) { c += skip(i, j) ? 0 : 1; });
    offset_[i + 1] = c;
  });
  std::size_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += offset_[i + 1];
    if (total > std::numeric_limits<std::uint32_t>::max())
      throw std::runtime_error("neighbour list larger than 2^32 entries: use fewer particles or a smaller coefh");
    offset_[i + 1] = static_cast<std::uint32_t>(total);
  }
  index_.resize(total);
  for_each_particle_balanced(n, [&](std::size_t i) {
    std::uint32_t k = offset_[i];
    if (k == offset_[i + 1]) return;  // nothing to list
    grid.for_each_neighbour(i, x, [&](std::size_t j, const Vec<D>&, Real) {
      if (!skip(i, j)) index_[k++] = static_cast<std::uint32_t>(j);
    });
  });
  x_ref_ = x;
  ++builds_;
}

template <int D>
bool NeighbourList<D>::stale(const std::vector<Vec<D>>& x) const {
  if (x.size() != x_ref_.size()) return true;
  // half the skin, less a margin for the motion within the next step (the symplectic
  // corrector sees positions half a step on): 0.4 skin
  const Real limit2 = 0.16 * skin_ * skin_;
  const Real moved2 =
      reduce_max<Real>(x.size(), 0.0, [&](std::size_t i) { return domain_.min_image(x[i], x_ref_[i]).squaredNorm(); });
  return moved2 >= limit2;
}

}  // namespace df
