#pragma once
// Loops over particles that run on the OpenMP threads only when there is enough work: below
// `min_parallel` iterations the loop is a plain serial loop that never enters the OpenMP runtime
// (an `if` clause still pays for a parallel region: measured at about a fifth of a step at
// N = 201). The body depends on the index alone, so the result is the same either way.

#include <omp.h>

#include <algorithm>
#include <cstddef>

namespace lfb {

/// Below this many particles a loop stays serial: the fork costs more than the work.
inline constexpr std::size_t kParallelMinParticles = 2048;

template <class Body>
inline void parallel_for(std::size_t n, Body&& body,
                         std::size_t min_parallel = kParallelMinParticles) {
  if (n < min_parallel) {
    for (std::size_t i = 0; i < n; ++i)
      body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    body(i);
}

/// The threads a parallel loop would use now (omp_get_max_threads, at least 1).
inline std::size_t thread_count() {
  return static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
}

/// max over i of term(i) (exact, so independent of the thread count).
template <class Term>
inline double parallel_max(std::size_t n, Term&& term,
                           std::size_t min_parallel = kParallelMinParticles) {
  double m = 0.0;
  if (n < min_parallel) {
    for (std::size_t i = 0; i < n; ++i)
      m = std::max(m, term(i));
    return m;
  }
#pragma omp parallel for schedule(static) reduction(max : m)
  for (std::size_t i = 0; i < n; ++i)
    m = std::max(m, term(i));
  return m;
}

}  // namespace lfb
