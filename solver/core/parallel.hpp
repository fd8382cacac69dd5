// The one place where the core uses OpenMP. Physics code calls these helpers and
// never writes a pragma itself, so the threading policy can change in one file.
//
// Determinism: loops write only to their own index (gather), and reductions use a
// fixed block decomposition that does not depend on the thread count, so results are
// bitwise identical for any number of threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace df {

inline int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

inline void set_threads(int n) {
#ifdef _OPENMP
  if (n > 0) omp_set_num_threads(n);
#else
  (void)n;
#endif
}

// fn(i) for i in [0, n). Iterations must be independent.
template <class Fn>
void for_each_particle(std::size_t n, Fn&& fn) {
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) fn(static_cast<std::size_t>(i));
}

// For loops whose cost varies a lot per particle (the pair passes, below): consecutive
// ranges of particles, one a thread, of about equal cost (NeighbourList::split
// sets them after each build, by the candidates of the particles that compute). A thread
// that takes the same range pass after pass finds its particles' fields in its own cache:
// on this project's 2-core VM, at times (whatever the host does with its two vCPUs), a
// dynamic schedule, which hands chunks to either thread, made the 2-D dam break 1.26
// times slower (docs/performance.md).
class ThreadRanges {
 public:
  // splits [0, n) into `parts` ranges of about equal sum of cost(i)
  template <class Cost>
  void balance(std::size_t n, int parts, Cost&& cost) {
    first_.assign(static_cast<std::size_t>(std::max(parts, 1)) + 1, n);
    first_[0] = 0;
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) total += cost(i);
    double sum = 0;
    std::size_t part = 1;
    for (std::size_t i = 0; i < n && part + 1 < first_.size(); ++i) {
      sum += cost(i);
      while (part + 1 < first_.size() && sum >= total * static_cast<double>(part) / (first_.size() - 1))
        first_[part++] = i + 1;
    }
    n_ = n;
  }
  // whether the ranges split n particles among `parts` threads
  bool fit(std::size_t n, int parts) const {
    return n == n_ && first_.size() == static_cast<std::size_t>(parts) + 1;
  }
  std::size_t first(int part) const { return first_[static_cast<std::size_t>(part)]; }
  int parts() const { return first_.empty() ? 0 : static_cast<int>(first_.size()) - 1; }

 private:
  std::vector<std::size_t> first_;  // range k is [first_[k], first_[k + 1])
  std::size_t n_ = 0;
};

// fn(i) for i in [0, n): thread k takes range k of `ranges` chunk by chunk, then helps
// the others with what is left of theirs (so the ranges' misestimates cost no waiting,
// and a team of another size still does every range); ranges that do not split n are one
// range [0, n), shared out chunk by chunk. fn is called from one place (its body is
// compiled once).
template <class Fn>
void for_each_particle_balanced(const ThreadRanges& ranges, std::size_t n, Fn&& fn) {
  constexpr std::size_t kChunk = 64;
  struct alignas(64) Next {  // the first particle of a range not yet handed out
    std::atomic<std::size_t> at;
    std::size_t end;
  };
  const bool split = ranges.fit(n, ranges.parts());
  const int parts = split ? ranges.parts() : 1;
  const std::unique_ptr<Next[]> next(new Next[static_cast<std::size_t>(parts)]);
  for (int r = 0; r < parts; ++r) {
    Next& x = next[static_cast<std::size_t>(r)];
    x.at.store(split ? ranges.first(r) : 0, std::memory_order_relaxed);
    x.end = split ? ranges.first(r + 1) : n;
  }
#pragma omp parallel
  {
#ifdef _OPENMP
    const int k = omp_get_thread_num();
#else
    const int k = 0;
#endif
    for (int s = 0; s < parts; ++s) {  // its own range first, then the others'
      Next& x = next[static_cast<std::size_t>((k + s) % parts)];
      for (;;) {
        const std::size_t b = x.at.fetch_add(kChunk, std::memory_order_relaxed);
        if (b >= x.end) break;
        for (std::size_t i = b, e = std::min(b + kChunk, x.end); i < e; ++i) fn(i);
      }
    }
  }
}

// fn(b) for blocks b = 0..n-1 of uneven cost, one block at a time per thread.
template <class Fn>
void for_each_block_balanced(std::size_t n, Fn&& fn) {
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t b = 0; b < count; ++b) fn(static_cast<std::size_t>(b));
}

// Largest value of fn(i); `init` if n == 0. max is exact, so any order gives the same.
template <class T, class Fn>
T reduce_max(std::size_t n, T init, Fn&& fn) {
  T result = init;
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) reduction(max : result)
  for (std::ptrdiff_t i = 0; i < count; ++i) result = std::max(result, fn(static_cast<std::size_t>(i)));
  return result;
}

template <class T, class Fn>
T reduce_min(std::size_t n, T init, Fn&& fn) {
  T result = init;
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) reduction(min : result)
  for (std::ptrdiff_t i = 0; i < count; ++i) result = std::min(result, fn(static_cast<std::size_t>(i)));
  return result;
}

// Sum of fn(i) in a fixed order: blocks of kBlock summed in parallel, then the block
// sums added serially. Independent of the thread count.
template <class T, class Fn>
T reduce_sum(std::size_t n, T zero, Fn&& fn) {
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<T> partial(blocks, zero);
  const auto nb = static_cast<std::ptrdiff_t>(blocks);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t b = 0; b < nb; ++b) {
    T s = zero;
    const std::size_t end = std::min(n, static_cast<std::size_t>(b + 1) * kBlock);
    for (std::size_t i = static_cast<std::size_t>(b) * kBlock; i < end; ++i) s += fn(i);
    partial[static_cast<std::size_t>(b)] = s;
  }
  T total = zero;
  for (const T& s : partial) total += s;
  return total;
}

}  // namespace df
