#include "lfb/measure/steady_state.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "lfb/measure/block_average.hpp"

namespace lfb {

SteadyState detect_steady_state(std::span<const double> series, const SteadyStateOptions& options) {
  SteadyState s;
  s.first_index = series.size();
  const std::size_t m = options.batch_size;
  const std::size_t k = m == 0 ? 0 : series.size() / m;
  if (k < options.min_batches || k < 2) return s;  // rule 4

  std::vector<double> z(k);
  for (std::size_t j = 0; j < k; ++j) {
    double sum = 0.0;
    for (std::size_t i = 0; i < m; ++i)
      sum += series[j * m + i];
    z[j] = sum / static_cast<double>(m);
  }
  // Rule 1. Σ (Z_j − Z̄_d)² for every d, adding batches from the end (Welford's update: no
  // cancellation when the mean is large against the scatter, as a bed height is).
  const std::size_t last = k / 2;
  std::vector<double> mser(last + 1);
  double mean = 0.0, m2 = 0.0;
  for (std::size_t j = k; j-- > 0;) {
    const auto count = static_cast<double>(k - j);
    const double delta = z[j] - mean;
    mean += delta / count;
    m2 += delta * (z[j] - mean);
    if (j <= last) mser[j] = m2 / (count * count);
  }
  std::size_t best = 0;
  for (std::size_t d = 1; d <= last; ++d)
    if (mser[d] < mser[best]) best = d;
  s.mser_index = best * m;
  if (best == last) {  // rule 2
    s.verdict = SteadyStateVerdict::still_settling;
    return s;
  }

  // Rule 3: the halves of the remainder.
  const std::span<const double> rest = series.subspan(s.mser_index);
  const std::size_t half = rest.size() / 2;
  const Estimate a = block_average(rest.first(half));
  const Estimate b = block_average(rest.subspan(half));
  const double error =
      std::sqrt(a.standard_error * a.standard_error + b.standard_error * b.standard_error);
  const double diff = b.mean - a.mean;
  s.drift_z = error > 0.0   ? diff / error
              : diff == 0.0 ? 0.0
                            : std::copysign(std::numeric_limits<double>::infinity(), diff);
  // The halves' errors come from few blocks each and are uncertain themselves: compare z with
  // the Student t quantile of the same two-sided level as drift_threshold standard normals.
  const double dof = static_cast<double>(a.blocks + b.blocks) - 2.0;
  const double threshold = options.drift_threshold / 3.0 * student_t_3sigma(dof);
  if (!(std::abs(s.drift_z) <= threshold)) {
    s.verdict = SteadyStateVerdict::drifting;
    return s;
  }
  s.found = true;
  s.verdict = SteadyStateVerdict::steady;
  s.first_index = s.mser_index;
  return s;
}

double student_t_3sigma(double dof) {
  // t quantile at 1 − 0.00135 (the two-sided level of ±3σ of a normal) by degrees of freedom,
  // linear in 1/ν between the tabulated ν; ν ≥ 60 is taken as normal.
  static constexpr double nu[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 15, 20, 30, 60};
  static constexpr double t[] = {235.8, 19.21, 9.22, 6.62, 5.51, 4.90, 4.53, 4.28,
                                 4.09,  3.96,  3.77, 3.59, 3.42, 3.27, 3.13};
  if (!(dof >= 1.0)) return t[0];
  if (dof >= 60.0) return 3.0 + (3.13 - 3.0) * 60.0 / dof;
  std::size_t k = 0;
  while (nu[k + 1] < dof)
    ++k;
  const double w = (1.0 / dof - 1.0 / nu[k]) / (1.0 / nu[k + 1] - 1.0 / nu[k]);
  return t[k] + w * (t[k + 1] - t[k]);
}

}  // namespace lfb
