#pragma once
// Sums over particles whose result does not depend on the thread count: the range is cut into
// blocks of a fixed size, each block is summed in index order (in parallel), and the block sums
// are added in block order.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "lfb/core/parallel.hpp"

namespace lfb {

inline constexpr std::size_t kSumBlock = 512;

/// Σ term(i) for i in [0, n), bit-identical for any number of OpenMP threads.
template <class Term>
double ordered_sum(std::size_t n, Term term) {
  const std::size_t blocks = (n + kSumBlock - 1) / kSumBlock;
  if (blocks <= 1) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      s += term(i);
    return s;
  }
  std::vector<double> partial(blocks, 0.0);
  parallel_for(
      blocks,
      [&](std::size_t b) {
        double s = 0.0;
        const std::size_t end = std::min(n, (b + 1) * kSumBlock);
        for (std::size_t i = b * kSumBlock; i < end; ++i)
          s += term(i);
        partial[b] = s;
      },
      8);
  double s = 0.0;
  for (double p : partial)
    s += p;
  return s;
}

}  // namespace lfb
