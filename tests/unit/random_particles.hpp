// Random positions filling a domain, sorted by a cell grid's order (the layout the
// neighbour searches expect), for the neighbour tests.
#pragma once

#include "core/cell_grid.hpp"

#include <random>
#include <vector>

namespace df::test {

template <int D>
std::vector<Vec<D>> sorted_random_positions(CellGrid<D>& grid, std::size_t n, std::mt19937& rng) {
  const Domain<D>& dom = grid.domain();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<D>> x(n);
  for (auto& p : x)
    for (int a = 0; a < D; ++a) p[a] = dom.lo[a] + u(rng) * (dom.hi[a] - dom.lo[a]);
  std::vector<std::uint32_t> order;
  grid.sort_order(x, order);
  std::vector<Vec<D>> xs(n);
  for (std::size_t k = 0; k < n; ++k) xs[k] = x[order[k]];
  return xs;
}

}  // namespace df::test
