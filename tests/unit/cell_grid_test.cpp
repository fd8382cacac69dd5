// Neighbour search against brute force over all pairs, with and without periodic axes.
#include "core/cell_grid.hpp"
#include "unit/random_particles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>

namespace df {
namespace {

template <int D>
void compare_with_brute_force(std::array<bool, D> periodic, std::uint32_t seed) {
  Domain<D> dom;
  dom.lo = Vec<D>::Zero();
  dom.hi = Vec<D>::Ones();
  dom.hi[0] = 1.3;
  dom.periodic = periodic;
  const double support = 0.11;
  CellGrid<D> grid(dom, support);
  std::mt19937 rng(seed);
  const std::vector<Vec<D>> xs = test::sorted_random_positions(grid, D == 2 ? 1500 : 3000, rng);

  std::size_t pairs = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    std::vector<std::size_t> found;
    grid.for_each_neighbour(i, xs, [&](std::size_t j, const Vec<D>& r, double r2) {
      found.push_back(j);
      const Vec<D> expect = dom.min_image(xs[i], xs[j]);
      ASSERT_LT((r - expect).norm(), 1e-12);
      ASSERT_NEAR(r2, expect.squaredNorm(), 1e-12);
    });
    std::vector<std::size_t> brute;
    for (std::size_t j = 0; j < xs.size(); ++j)
      if (j != i && dom.min_image(xs[i], xs[j]).squaredNorm() < support * support) brute.push_back(j);
    std::vector<std::size_t> sorted = found;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(sorted, brute) << "particle " << i;
    ASSERT_EQ(std::set<std::size_t>(found.begin(), found.end()).size(), found.size()) << "duplicates";
    pairs += found.size();
  }
  EXPECT_GT(pairs, xs.size());  // the test saw real neighbourhoods
}

TEST(CellGrid, MatchesBruteForce2D) { compare_with_brute_force<2>({false, false}, 1); }
TEST(CellGrid, MatchesBruteForce2DPeriodicX) { compare_with_brute_force<2>({true, false}, 2); }
TEST(CellGrid, MatchesBruteForce2DPeriodicBoth) { compare_with_brute_force<2>({true, true}, 3); }
TEST(CellGrid, MatchesBruteForce3D) { compare_with_brute_force<3>({false, false, false}, 4); }
TEST(CellGrid, MatchesBruteForce3DPeriodicYZ) { compare_with_brute_force<3>({false, true, true}, 5); }
TEST(CellGrid, MatchesBruteForce3DPeriodicAll) { compare_with_brute_force<3>({true, true, true}, 6); }

TEST(CellGrid, RejectsPeriodicAxisShorterThanThreeSupports) {
  Domain<2> dom;
  dom.lo = Vec<2>::Zero();
  dom.hi = Vec<2>(1.0, 0.25);
  dom.periodic = {false, true};
  EXPECT_THROW(CellGrid<2>(dom, 0.1), std::invalid_argument);
}

// Stable within a cell, cells along the Morton curve: (0,0) (1,0) (0,1) (1,1) (2,0) ...
TEST(CellGrid, SortIsStableAndFollowsTheMortonCurve) {
  Domain<2> dom;
  dom.lo = Vec<2>::Zero();
  dom.hi = Vec<2>::Ones();
  CellGrid<2> grid(dom, 0.25);  // 4 x 4 cells
  std::vector<Vec<2>> x = {{0.9, 0.9}, {0.1, 0.1}, {0.95, 0.95}, {0.12, 0.1}, {0.1, 0.3}, {0.3, 0.1}, {0.6, 0.1}};
  std::vector<std::uint32_t> order;
  grid.sort_order(x, order);
  // cells: 0 -> (3,3), 1 -> (0,0), 2 -> (3,3), 3 -> (0,0), 4 -> (0,1), 5 -> (1,0), 6 -> (2,0)
  EXPECT_EQ(order, (std::vector<std::uint32_t>{1, 3, 5, 4, 6, 0, 2}));
}

}  // namespace
}  // namespace df
