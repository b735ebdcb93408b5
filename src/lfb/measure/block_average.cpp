#include "lfb/measure/block_average.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace lfb {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean_of(std::span<const double> x) {
  double s = 0.0;
  for (double v : x)
    s += v;
  return s / static_cast<double>(x.size());
}

}  // namespace

CorrelationTime integrated_correlation_time(std::span<const double> series, std::size_t max_window,
                                            double window_factor) {
  const std::size_t n = series.size();
  if (n < 2) return {1.0, 0, false};
  const double mean = mean_of(series);
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i)
    y[i] = series[i] - mean;
  // C(t) = (1/N) Σ_{i<N−t} y_i y_{i+t}: the positive-definite estimator (Priestley 1981).
  auto autocovariance = [&](std::size_t t) {
    double s = 0.0;
    for (std::size_t i = 0; i + t < n; ++i)
      s += y[i] * y[i + t];
    return s / static_cast<double>(n);
  };
  const double c0 = autocovariance(0);
  if (!(c0 > 0.0)) return {1.0, 0, true};
  const std::size_t last = std::min(max_window, n - 1);
  double tau = 1.0;
  for (std::size_t m = 1; m <= last; ++m) {
    tau += 2.0 * autocovariance(m) / c0;
    if (static_cast<double>(m) >= window_factor * tau) return {tau, m, true};
  }
  return {tau, last, false};
}

Estimate block_average(std::span<const double> series) {
  const std::size_t n = series.size();
  Estimate e;
  if (n == 0) {
    e.mean = e.standard_error = kNaN;
    return e;
  }
  e.mean = mean_of(series);
  if (n < 2) {
    e.standard_error = kNaN;
    e.block_length = 1;
    e.blocks = 1;
    return e;
  }
  const CorrelationTime tau = integrated_correlation_time(series, n / kMinBlocks);
  e.correlation_time_samples = tau.samples;
  // At least two blocks, so there is a variance to take, even when the rule asks for longer ones.
  const double wanted = std::ceil(kBlockLengthFactor * std::max(tau.samples, 0.0));
  const std::size_t b = std::clamp<std::size_t>(static_cast<std::size_t>(wanted), 1, n / 2);
  const std::size_t k = n / b;
  // The blocks tile the last k·b samples: the few dropped lie at the start, nearest the transient.
  const std::size_t first = n - k * b;
  std::vector<double> block_means(k);
  for (std::size_t j = 0; j < k; ++j)
    block_means[j] = mean_of(series.subspan(first + j * b, b));
  const double grand = mean_of(block_means);
  double ss = 0.0;
  for (double m : block_means)
    ss += (m - grand) * (m - grand);
  const double block_variance = ss / static_cast<double>(k - 1);
  // Var(x̄) = Var(block mean) · b / N: the mean is over all N samples, not only the k·b blocked.
  e.standard_error = std::sqrt(block_variance * static_cast<double>(b) / static_cast<double>(n));
  e.block_length = b;
  e.blocks = k;
  e.reliable = tau.converged && k >= kMinBlocks;
  return e;
}

SeedEstimate combine_seeds(std::span<const Estimate> runs) {
  SeedEstimate c;
  c.seeds = runs.size();
  if (runs.empty()) {
    c.mean = c.standard_error = c.within_error = c.between_error = kNaN;
    return c;
  }
  const auto n = static_cast<double>(runs.size());
  // Unweighted: the seeds are equally long runs of one case, and weighting by 1/se² would let a
  // run whose error came out small by chance dominate (se is itself uncertain by ~1/√(2K)).
  double sum = 0.0, sum_var = 0.0;
  bool all_reliable = true;
  for (const Estimate& r : runs) {
    sum += r.mean;
    sum_var += r.standard_error * r.standard_error;
    all_reliable = all_reliable && r.reliable;
  }
  c.mean = sum / n;
  c.within_error = std::sqrt(sum_var) / n;
  if (runs.size() == 1) {
    c.between_error = kNaN;
    c.standard_error = c.within_error;
  } else {
    double ss = 0.0;
    for (const Estimate& r : runs)
      ss += (r.mean - c.mean) * (r.mean - c.mean);
    c.between_error = std::sqrt(ss / (n - 1.0) / n);
    // The spread of the seed means holds every source of error, seed-dependent states too; but
    // with 3 seeds it has 2 degrees of freedom and can come out far too small by chance. The
    // runs' own noise is a floor it cannot honestly go below: take the larger.
    c.standard_error = std::max(c.within_error, c.between_error);
  }
  c.reliable = all_reliable && runs.size() >= kMinSeeds;
  return c;
}

}  // namespace lfb
