// ThreadRanges (core/parallel.hpp): consecutive ranges that cover every particle once, of
// about equal cost, and the loop over them visits each index once whatever the team
// (ranges split for it or for another team), and with ranges that do not split n.
#include "core/parallel.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace df {
namespace {

// cost 1 for the first 3/4 of the particles, 9 for the rest: an equal split by count would
// give the second thread 3.25 times the first's cost
double cost(std::size_t i, std::size_t n) { return i < 3 * n / 4 ? 1.0 : 9.0; }

TEST(ThreadRanges, CoverInOrderWithAboutEqualCost) {
  const std::size_t n = 10000;
  for (int parts : {1, 2, 3, 7}) {
    ThreadRanges r;
    r.balance(n, parts, [&](std::size_t i) { return cost(i, n); });
    ASSERT_TRUE(r.fit(n, parts));
    EXPECT_FALSE(r.fit(n + 1, parts));
    EXPECT_FALSE(r.fit(n, parts + 1));
    EXPECT_EQ(r.first(0), 0u);
    EXPECT_EQ(r.first(parts), n);
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) total += cost(i, n);
    for (int k = 0; k < parts; ++k) {
      ASSERT_LE(r.first(k), r.first(k + 1));
      double sum = 0;
      for (std::size_t i = r.first(k); i < r.first(k + 1); ++i) sum += cost(i, n);
      // each range within one particle's largest cost (9) of the even share
      EXPECT_NEAR(sum, total / parts, 9.0) << "range " << k << " of " << parts;
    }
  }
}

TEST(ThreadRanges, FewerParticlesThanParts) {
  ThreadRanges r;
  r.balance(2, 4, [](std::size_t) { return 1.0; });
  EXPECT_EQ(r.first(0), 0u);
  EXPECT_EQ(r.first(4), 2u);
  for (int k = 0; k < 4; ++k) EXPECT_LE(r.first(k), r.first(k + 1));
}

void expect_each_once(const ThreadRanges& r, std::size_t n) {
  std::vector<int> visits(n, 0);
  for_each_particle_balanced(r, n, [&](std::size_t i) { ++visits[i]; });  // each i its own entry
  std::size_t wrong = 0;
  for (int v : visits) wrong += v != 1;
  EXPECT_EQ(wrong, 0u);
}

TEST(ThreadRanges, LoopVisitsEachParticleOnce) {
  const std::size_t n = 5003;
  const int threads = max_threads();
  for (int team : {1, 2, 3}) {
    set_threads(team);
    ThreadRanges fitting;
    fitting.balance(n, max_threads(), [&](std::size_t i) { return cost(i, n); });
    expect_each_once(fitting, n);
    ThreadRanges other_team;  // split for another team: every range done all the same
    other_team.balance(n, max_threads() + 1, [&](std::size_t i) { return cost(i, n); });
    expect_each_once(other_team, n);
    expect_each_once(ThreadRanges{}, n);  // never split
    ThreadRanges other_n;
    other_n.balance(n - 1, max_threads(), [&](std::size_t i) { return cost(i, n); });
    expect_each_once(other_n, n);
  }
  set_threads(threads);
}

}  // namespace
}  // namespace df
