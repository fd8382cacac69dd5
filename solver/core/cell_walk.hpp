// The cells a particle at p visits in the plain walk (NeighbourSearch::Walk): the grid's
// walk around p's cell, less the cells whose nearest face is a reach or more from p
// (CellGrid::face_gaps: they hold nothing within the reach), in the walk's order, as
// ranges of particles (consecutive cells merged).
// Consecutive particles share a cell, so each thread keeps the last cell's non-empty
// cells, keyed by the build (a number no other build has had) and the cell.
#pragma once

#include "core/cell_grid.hpp"
#include "core/types.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace df {

// fn(begin, end, shift) for each cell of the walk of p that can hold a particle within
// sqrt(reach2) of it; `build` names the grid's state (the sort it was built with)
template <int D, class Fn>
void cell_walk(const CellGrid<D>& grid, std::uint64_t build, const Vec<D>& p, Real reach2, Fn&& fn) {
  struct Cell {
    std::uint32_t begin, end;
    Vec<D> shift;
    std::array<std::uint8_t, D> at;  // offset + k along each axis
  };
  struct Cache {
    std::uint64_t build = 0;
    std::array<int, D> cell{};
    std::vector<Cell> cells;
  };
  thread_local Cache cache;
  const std::array<int, D> c = grid.cell_of(p);
  const int k = grid.subdivision();
  if (cache.build != build || cache.cell != c) {
    cache.build = build;
    cache.cell = c;
    cache.cells.clear();
    grid.for_each_neighbour_range(c, [&](std::uint32_t b, std::uint32_t e, const Vec<D>& shift,
                                         const std::array<int, D>& off) {
      if (e == b) return;
      Cell cell{b, e, shift, {}};
      for (int a = 0; a < D; ++a) cell.at[static_cast<std::size_t>(a)] = static_cast<std::uint8_t>(off[a] + k);
      cache.cells.push_back(cell);
    });
  }
  std::array<std::array<Real, 5>, D> gap2;
  grid.face_gaps(p, c, gap2);
  const Real beyond = reach2 * (1 + 1e-9);  // the round-off of the faces
  // the cells kept, a range where one ends where the next begins with the same shift
  std::uint32_t begin = 0, end = 0;
  const Vec<D>* shift = nullptr;
  for (const Cell& cell : cache.cells) {
    Real g = 0;
    for (int a = 0; a < D; ++a) g += gap2[static_cast<std::size_t>(a)][cell.at[static_cast<std::size_t>(a)]];
    if (!(g < beyond)) continue;
    if (shift && cell.begin == end && cell.shift == *shift) {
      end = cell.end;
      continue;
    }
    if (shift) fn(begin, end, *shift);
    begin = cell.begin;
    end = cell.end;
    shift = &cell.shift;
  }
  if (shift) fn(begin, end, *shift);
}

}  // namespace df
