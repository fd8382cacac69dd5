// The one place where the core uses OpenMP. Physics code calls these helpers and
// never writes a pragma itself, so the threading policy can change in one file.
//
// Determinism: loops write only to their own index (gather), and reductions use a
// fixed block decomposition that does not depend on the thread count, so results are
// bitwise identical for any number of threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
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

// Same, with a dynamic schedule for loops whose cost varies a lot per particle.
template <class Fn>
void for_each_particle_balanced(std::size_t n, Fn&& fn) {
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t i = 0; i < count; ++i) fn(static_cast<std::size_t>(i));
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
