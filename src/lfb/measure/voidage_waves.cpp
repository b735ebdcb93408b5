#include "lfb/measure/voidage_waves.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "lfb/geometry/axial_cells.hpp"

namespace lfb {

double percus_yevick_structure_factor(double phi) {
  const double liquid = 1.0 - phi;
  return liquid * liquid * liquid * liquid / ((1.0 + 2.0 * phi) * (1.0 + 2.0 * phi));
}

double random_suspension_cell_rms(double phi, double column_diameter_m, double cell_height_m,
                                  double particle_diameter_m) {
  if (!(phi > 0.0) || !(cell_height_m > 0.0) || !(particle_diameter_m > 0.0)) return 0.0;
  const double a = 0.5 * particle_diameter_m, h = cell_height_m;
  // c(ζ): the part of the sphere centred at ζ that lies in [0, h]; a cubic between the
  // breakpoints ζ = ±a, h ± a, so 4-point Gauss–Legendre integrates c² exactly piece by piece.
  auto inside = [&](double zeta) {
    return sphere_volume_below(zeta, a, h) - sphere_volume_below(zeta, a, 0.0);
  };
  std::array<double, 4> breaks = {-a, a, h - a, h + a};
  std::sort(breaks.begin(), breaks.end());
  constexpr std::array<double, 4> node = {-0.8611363115940526, -0.3399810435848563,
                                          0.3399810435848563, 0.8611363115940526};
  constexpr std::array<double, 4> weight = {0.3478548451374538, 0.6521451548625461,
                                            0.6521451548625461, 0.3478548451374538};
  double integral = 0.0;  // ∫ c(ζ)² dζ [m⁷]
  for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
    const double mid = 0.5 * (breaks[piece] + breaks[piece + 1]),
                 half = 0.5 * (breaks[piece + 1] - breaks[piece]);
    for (std::size_t q = 0; q < node.size(); ++q) {
      const double c = inside(mid + half * node[q]);
      integral += half * weight[q] * c * c;
    }
  }
  const double v_p =
      std::numbers::pi / 6.0 * particle_diameter_m * particle_diameter_m * particle_diameter_m;
  const double area = std::numbers::pi / 4.0 * column_diameter_m * column_diameter_m;
  const double poisson = phi * integral / (v_p * area * h * h);
  return std::sqrt(poisson * percus_yevick_structure_factor(phi));
}

TravellingWave travelling_wave(std::span<const double> dev, std::size_t cells, std::size_t begin,
                               std::size_t end, std::size_t gap, double cell_height_m,
                               double sample_interval_s, std::size_t max_lag) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TravellingWave w{nan, nan, 0.0};
  const std::size_t samples = cells > 0 ? dev.size() / cells : 0;
  end = std::min(end, samples);
  if (gap == 0 || gap >= cells || begin >= end) return w;
  const auto lags = static_cast<std::ptrdiff_t>(max_lag);
  std::vector<double> corr(2 * max_lag + 1, 0.0);
  for (std::ptrdiff_t lag = -lags; lag <= lags; ++lag) {
    double sab = 0.0, saa = 0.0, sbb = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      const std::ptrdiff_t later = static_cast<std::ptrdiff_t>(i) + lag;
      if (later < 0 || later >= static_cast<std::ptrdiff_t>(samples)) continue;
      const double* low = dev.data() + i * cells;
      const double* high = dev.data() + static_cast<std::size_t>(later) * cells + gap;
      for (std::size_t k = 0; k + gap < cells; ++k) {
        sab += low[k] * high[k];
        saa += low[k] * low[k];
        sbb += high[k] * high[k];
      }
    }
    corr[static_cast<std::size_t>(lag + lags)] =
        saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 0.0;
  }
  std::size_t peak = 0;
  for (std::size_t q = 1; q < corr.size(); ++q)
    if (corr[q] > corr[peak]) peak = q;
  w.correlation = corr[peak];
  if (w.correlation < 0.3 || peak == 0 || peak + 1 == corr.size()) return w;
  // The parabola through the peak and its neighbours: its vertex, in samples from the peak.
  const double left = corr[peak - 1], mid = corr[peak], right = corr[peak + 1];
  const double curvature = left - 2.0 * mid + right;
  const double shift = curvature < 0.0 ? 0.5 * (left - right) / curvature : 0.0;
  const double lag = static_cast<double>(peak) - static_cast<double>(max_lag) + shift;
  w.lag_s = lag * sample_interval_s;
  if (std::abs(lag) < 1.5) return w;  // faster than the samples resolve: the cells move together
  w.speed_m_s = static_cast<double>(gap) * cell_height_m / w.lag_s;
  return w;
}

}  // namespace lfb
