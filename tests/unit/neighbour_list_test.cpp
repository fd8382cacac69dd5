// The three neighbour searches (lists, the cell walk over a mask and the plain walk) visit
// the same neighbours in the same order with the same r and r2, bit for bit, after the
// particles have moved within the skin, and gather the same into a batch
// (core/neighbour_batch.hpp); any_listed agrees. Walls among walls list nothing, pairs of walls are
// left out, periodic axes wrap.
#include "core/cell_grid.hpp"
#include "core/neighbour_list_impl.hpp"
#include "unit/random_particles.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <tuple>
#include <vector>

namespace df {
namespace {

template <int D>
struct Visit {
  std::size_t j;
  Vec<D> r;
  Real r2;
};

// `subdivision` 2: half cells, the walk over 5^D of them
template <int D>
void compare_searches(std::array<bool, D> periodic, std::uint32_t seed, int subdivision = 1) {
  Domain<D> dom;
  dom.lo = Vec<D>::Zero();
  dom.hi = Vec<D>::Ones();
  dom.hi[0] = 1.4;
  dom.periodic = periodic;
  const Real support = 0.1, skin = 0.15 * support;
  CellGrid<D> grid(dom, support + skin, subdivision);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(0.0, 1.0);
  const std::vector<Vec<D>> xs = test::sorted_random_positions(grid, D == 2 ? 2000 : 4000, rng);
  // walls: everything below z = 0.3 (a thick wall: its deep part has only walls around)
  std::vector<std::uint8_t> wall(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) wall[i] = xs[i][D - 1] < 0.3;
  const auto is_wall = [&](std::size_t i) { return wall[i] != 0; };

  NeighbourList<D> lists(dom, support, skin, NeighbourSearch::Lists);
  NeighbourList<D> cells(dom, support, skin, NeighbourSearch::Cells);
  NeighbourList<D> walk(dom, support, skin, NeighbourSearch::Walk);
  lists.build(grid, xs, is_wall);
  cells.build(grid, xs, is_wall);
  walk.build(grid, xs, is_wall);
  EXPECT_EQ(cells.search(), NeighbourSearch::Cells);
  EXPECT_EQ(walk.search(), NeighbourSearch::Walk);

  // every particle moves by less than 0.4 skin (the lists stay valid), wrapped where periodic
  std::vector<Vec<D>> moved = xs;
  for (auto& p : moved) {
    Vec<D> d;
    for (int a = 0; a < D; ++a) d[a] = u(rng) - 0.5;
    p += (0.39 * skin * u(rng) / d.norm()) * d;
    for (int a = 0; a < D; ++a)
      if (periodic[static_cast<std::size_t>(a)]) {
        const Real L = dom.hi[a] - dom.lo[a];
        if (p[a] < dom.lo[a]) p[a] += L;
        if (p[a] >= dom.hi[a]) p[a] -= L;
      }
  }
  ASSERT_FALSE(lists.stale(moved));

  std::size_t pairs = 0, silent_walls = 0;
  for (std::size_t i = 0; i < moved.size(); ++i) {
    std::vector<Visit<D>> a;
    lists.for_each_neighbour(i, moved, [&](std::size_t j, const Vec<D>& r, Real r2) { a.push_back({j, r, r2}); });
    for (const NeighbourList<D>* search : {&cells, &walk}) {
      std::vector<Visit<D>> b;
      search->for_each_neighbour(i, moved, [&](std::size_t j, const Vec<D>& r, Real r2) { b.push_back({j, r, r2}); });
      ASSERT_EQ(a.size(), b.size()) << "particle " << i;
      for (std::size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a[k].j, b[k].j) << "particle " << i << ", neighbour " << k;
        ASSERT_EQ(std::memcmp(a[k].r.data(), b[k].r.data(), sizeof(Real) * D), 0);
        ASSERT_EQ(std::memcmp(&a[k].r2, &b[k].r2, sizeof(Real)), 0);
      }
    }
    for (const Visit<D>& v : a) {
      ASSERT_NE(v.j, i) << "a particle was its own neighbour";
      ASSERT_FALSE(wall[i] && wall[v.j]) << "a pair of walls was visited";
    }
    // the batches the pair loops take hold the same, in the same order
    for (const NeighbourList<D>* search : {&lists, &cells, &walk}) {
      NeighbourBatch<D> batch;
      search->gather(i, moved, batch);
      ASSERT_EQ(batch.n, a.size()) << "particle " << i;
      for (std::size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(batch.j[k], a[k].j);
        for (int c = 0; c < D; ++c) ASSERT_EQ(std::memcmp(&batch.r[c][k], &a[k].r[c], sizeof(Real)), 0);
        ASSERT_EQ(std::memcmp(&batch.r2[k], &a[k].r2, sizeof(Real)), 0);
      }
    }
    // the pairs the lists hold (within support + skin at the build), against a predicate
    for (std::size_t m : {3u, 7u, 50u}) {
      const auto pred = [&](std::size_t j) { return !wall[j] && j % m == 0; };
      ASSERT_EQ(lists.any_listed(i, pred), cells.any_listed(i, pred)) << "particle " << i << ", m " << m;
      ASSERT_EQ(lists.any_listed(i, pred), walk.any_listed(i, pred)) << "particle " << i << ", m " << m;
    }
    pairs += a.size();
    silent_walls += wall[i] && !lists.any_listed(i, [](std::size_t) { return true; });
  }
  EXPECT_GT(pairs, 5 * moved.size());  // real neighbourhoods
  EXPECT_GT(silent_walls, moved.size() / 20);  // and walls that list nothing
}

TEST(NeighbourList, CellWalkMatchesTheLists2D) { compare_searches<2>({false, false}, 11); }
TEST(NeighbourList, CellWalkMatchesTheLists2DPeriodicX) { compare_searches<2>({true, false}, 12); }
TEST(NeighbourList, CellWalkMatchesTheLists3D) { compare_searches<3>({false, false, false}, 13); }
TEST(NeighbourList, CellWalkMatchesTheLists3DPeriodicXY) { compare_searches<3>({true, true, false}, 14); }
TEST(NeighbourList, HalfCellsWalkMatchesTheLists2DPeriodicX) { compare_searches<2>({true, false}, 15, 2); }
TEST(NeighbourList, HalfCellsWalkMatchesTheLists3D) { compare_searches<3>({false, false, false}, 16, 2); }
TEST(NeighbourList, HalfCellsWalkMatchesTheLists3DPeriodicXY) { compare_searches<3>({true, true, false}, 17, 2); }

}  // namespace
}  // namespace df
