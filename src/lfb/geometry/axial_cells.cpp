#include "lfb/geometry/axial_cells.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lfb {

double sphere_volume_below(double zc, double r, double t) {
  // A cap of height h = t − (zc − r), 0 ≤ h ≤ 2r: V = π h² (3r − h) / 3.
  const double h = std::clamp(t - (zc - r), 0.0, 2.0 * r);
  return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
}

namespace {
// The column's height in whole cells, the nearest to the asked cell height.
std::size_t cell_count(const Column& column, double cell_height_m) {
  return static_cast<std::size_t>(std::max(1.0, std::round(column.height_m / cell_height_m)));
}
}  // namespace

AxialCells::AxialCells(const Column& column, double cell_height_m)
    : height_m_(column.height_m / static_cast<double>(cell_count(column, cell_height_m))),
      cell_volume_m3_(column.cross_section_m2() * height_m_),
      solid_volume_m3_(cell_count(column, cell_height_m), 0.0),
      solid_fraction_(solid_volume_m3_.size(), 0.0),
      solid_flux_m_s_(solid_volume_m3_.size(), 0.0) {}

std::size_t AxialCells::cell_of(double z_m) const {
  const double f = z_m / height_m_;
  if (!(f > 0.0)) return 0;
  return std::min(count() - 1, static_cast<std::size_t>(f));
}

void AxialCells::update(const Particles& p) {
  std::fill(solid_volume_m3_.begin(), solid_volume_m3_.end(), 0.0);
  std::fill(solid_flux_m_s_.begin(), solid_flux_m_s_.end(), 0.0);
  const std::size_t n = count();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double zc = p.z[i], r = p.radius[i];
    const double full = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const std::size_t lo = cell_of(zc - r), hi = cell_of(zc + r);
    // Volume below each face the sphere spans; the first and last cell take what lies beyond.
    double below = 0.0;
    for (std::size_t k = lo; k <= hi; ++k) {
      const double top = k + 1 == n || k == hi
                             ? full
                             : sphere_volume_below(zc, r, static_cast<double>(k + 1) * height_m_);
      solid_volume_m3_[k] += top - below;
      solid_flux_m_s_[k] += (top - below) * p.vz[i];
      below = top;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    solid_fraction_[k] = solid_volume_m3_[k] / cell_volume_m3_;
    solid_flux_m_s_[k] /= cell_volume_m3_;
  }
}

}  // namespace lfb
