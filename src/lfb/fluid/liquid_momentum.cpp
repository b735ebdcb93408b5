#include "lfb/fluid/liquid_momentum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lfb/core/error.hpp"
#include "lfb/core/ordered_sum.hpp"
#include "lfb/core/parallel.hpp"

namespace lfb {

namespace {
// The Gaussian is cut at 3σ_ε; a cell centre that rounding puts a hair beyond the cut (σ_ε a
// fraction of the cell height: 3σ_ε = 2 cells) is kept, so that every cell keeps the same weights
// and a uniform profile stays uniform.
constexpr double kTruncation = 3.0 + 1e-9;
double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}
}  // namespace

LiquidMomentum::LiquidMomentum(const LiquidMomentumSettings& s, const AxialCells& cells,
                               double max_diameter_m)
    : s_(s),
      cells_(cells.count()),
      grid_(cells.grid()),
      h_(cells.cell_height_m()),
      span_(static_cast<std::size_t>(std::floor(max_diameter_m / cells.cell_height_m())) + 2) {
  volume_m3_.resize(cells_);
  inside_.resize(cells_);
  for (std::size_t k = 0; k < cells_; ++k) {
    volume_m3_[k] = cells.cell_volume_m3(k);
    inside_[k] = volume_m3_[k] / cells.cell_volume_m3();
  }
  build_smoothing(s.sigma_m);
  for (auto* a : {&eps_, &q_, &u_, &convection_, &acceleration_, &drag_, &smoothed_drag_,
                  &time_term_, &gradient_, &read_, &rhs_})
    a->assign(cells_, 0.0);
}

void LiquidMomentum::build_smoothing(double sigma) {
  lo_.assign(cells_, 0);
  width_.assign(cells_, 1);
  if (sigma <= 0.0 || cells_ < 2) {  // the identity
    band_ = 1;
    weight_.assign(cells_, 1.0);
    for (std::size_t j = 0; j < cells_; ++j)
      lo_[j] = static_cast<std::uint32_t>(j);
    return;
  }
  // Cells m h away are kept while m h <= 3σ_ε (their images lie at such distances too).
  const auto reach = static_cast<std::size_t>(std::floor(kTruncation * sigma / h_));
  band_ = std::min(cells_, 2 * reach + 1);
  weight_.assign(cells_ * band_, 0.0);
  const double H = grid_.lid_m;
  for (std::size_t j = 0; j < cells_; ++j) {
    const std::size_t lo = j > reach ? j - reach : 0, hi = std::min(cells_, j + reach + 1);
    lo_[j] = static_cast<std::uint32_t>(lo);
    width_[j] = static_cast<std::uint32_t>(hi - lo);
    const double zj = grid_.centre_m(j);
    double total = 0.0;
    for (std::size_t k = lo; k < hi; ++k) {
      const double zk = grid_.centre_m(k);
      double w = 0.0;
      // The source and its mirror images in the bottom and the lid: what the Gaussian would
      // spread outside the column stays in it.
      for (const double image : {zj, -zj, 2.0 * H - zj}) {
        const double u = (zk - image) / sigma;
        if (std::abs(u) <= kTruncation) w += std::exp(-0.5 * u * u);
      }
      w *= inside_[k];  // a cut cell takes its part of what a whole one would
      weight_[j * band_ + (k - lo)] = w;
      total += w;
    }
    // Each source's weights sum to 1: S moves a cell's content, it neither makes nor loses any.
    for (std::size_t k = lo; k < hi; ++k)
      weight_[j * band_ + (k - lo)] /= total;
  }
}

void LiquidMomentum::smooth(const std::vector<double>& in, std::vector<double>& out) const {
  out.assign(cells_, 0.0);
  for (std::size_t j = 0; j < cells_; ++j)
    for (std::size_t m = 0; m < width_[j]; ++m)
      out[lo_[j] + m] += weight_[j * band_ + m] * in[j];
}

void LiquidMomentum::smooth_transposed(const std::vector<double>& in,
                                       std::vector<double>& out) const {
  out.assign(cells_, 0.0);
  for (std::size_t j = 0; j < cells_; ++j) {
    double sum = 0.0;
    for (std::size_t m = 0; m < width_[j]; ++m)
      sum += weight_[j * band_ + m] * in[lo_[j] + m];
    out[j] = sum;
  }
}

void LiquidMomentum::smooth_per_volume(const std::vector<double>& in,
                                       std::vector<double>& out) const {
  // What each cell holds (in whole cells) is smoothed, then put over its own volume.
  std::vector<double> held(cells_);
  for (std::size_t k = 0; k < cells_; ++k)
    held[k] = in[k] * inside_[k];
  smooth(held, out);
  for (std::size_t k = 0; k < cells_; ++k)
    out[k] /= inside_[k];
}

void LiquidMomentum::update_interval(const Particles& p, const AxialCells& cells) {
  smooth_per_volume(cells.solid_fractions(), eps_);
  for (std::size_t k = 0; k < cells_; ++k) {
    eps_[k] = 1.0 - eps_[k];
    if (!(eps_[k] > 0.0))
      throw SimulationError("the liquid's momentum: a cell holds no liquid (solid fraction " +
                            std::to_string(1.0 - eps_[k]) +
                            " at z = " + std::to_string(grid_.centre_m(k)) + " m)");
  }
  update_convection(cells);
  update_caps(p);
}

void LiquidMomentum::update_convection(const AxialCells& cells) {
  smooth_per_volume(cells.solid_volume_fluxes(), q_);
  const double u_sf = s_.superficial_velocity_m_s, rho = s_.density_kg_m3;
  for (std::size_t k = 0; k < cells_; ++k) {
    q_[k] = u_sf - q_[k];  // continuity: ε u + j_s = u_sf
    u_[k] = q_[k] / eps_[k];
  }
  // Momentum flux ρ q²/ε through the faces: pure liquid at u_sf below the distributor and above
  // the lid, the mean of the two cells between them; over each cell's height in the column.
  auto flux = [&](std::size_t face) {
    if (face == 0 || face == cells_) return u_sf * u_sf;
    return 0.5 * (q_[face - 1] * u_[face - 1] + q_[face] * u_[face]);
  };
  auto velocity = [&](std::size_t k, bool below) {
    if (below) return k == 0 ? u_sf : u_[k - 1];
    return k + 1 == cells_ ? u_sf : u_[k + 1];
  };
  for (std::size_t k = 0; k < cells_; ++k) {
    convection_[k] = s_.inertia ? rho * (flux(k + 1) - flux(k)) / (h_ * inside_[k]) : 0.0;
    acceleration_[k] = u_[k] * (velocity(k, false) - velocity(k, true)) / (2.0 * h_);
  }
}

void LiquidMomentum::update_caps(const Particles& p) {
  const std::size_t n = p.size();
  first_cell_.resize(n);
  share_.assign(n * span_, 0.0);
  row_first_.resize(n);
  row_width_ = std::min(cells_, span_ + band_ - 1);
  row_.assign(n * row_width_, 0.0);
  const auto last = static_cast<double>(cells_ - 1);
  parallel_for(n, [&](std::size_t i) {
    const double z = p.z[i] - grid_.origin_m, r = p.radius[i];  // above the first face
    const auto cell = [&](double zz) {
      return static_cast<std::size_t>(std::clamp(std::floor(zz / h_), 0.0, last));
    };
    const std::size_t c0 = cell(z - r), c1 = std::min(cell(z + r), c0 + span_ - 1);
    first_cell_[i] = static_cast<std::uint32_t>(c0);
    // The part below the cell's top less the part below its bottom; what is pressed through the
    // bottom or the lid counts in the end cell, as AxialCells counts it.
    const double v = sphere_volume(r);
    double below = 0.0;
    for (std::size_t c = c0; c <= c1; ++c) {
      const double top = c == c1 ? v : sphere_volume_below(z, r, static_cast<double>(c + 1) * h_);
      share_[i * span_ + (c - c0)] = (top - below) / v;
      below = top;
    }
    // B_il = V_i Σ_k C_ik S_lk: the particle's volume spread as S spreads its cells.
    const std::size_t first = std::min<std::size_t>(lo_[c0], cells_ - row_width_);
    row_first_[i] = static_cast<std::uint32_t>(first);
    for (std::size_t c = c0; c <= c1; ++c)
      for (std::size_t m = 0; m < width_[c]; ++m)
        row_[i * row_width_ + (lo_[c] + m - first)] +=
            v * share_[i * span_ + (c - c0)] * weight_[c * band_ + m];
  });
}

double LiquidMomentum::row_dot(std::size_t i, const std::vector<double>& v) const {
  double s = 0.0;
  for (std::size_t m = 0; m < row_width_; ++m)
    s += row_[i * row_width_ + m] * v[row_first_[i] + m];
  return s;
}

void LiquidMomentum::factorize(const Particles& p, const std::vector<double>& added_mass_kg) {
  // K = V E/ρ + Bᵀ m⁻¹ B, symmetric positive definite; dense (cells²), factored in place.
  const std::size_t nc = cells_;
  factor_.assign(nc * nc, 0.0);
  for (std::size_t l = 0; l < nc; ++l)
    factor_[l * nc + l] = s_.inertia ? volume_m3_[l] * eps_[l] / s_.density_kg_m3 : 1.0;
  if (!s_.inertia) return;  // no time term: K is never used
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double inv_m = 1.0 / (p.mass[i] + (added_mass_kg.empty() ? 0.0 : added_mass_kg[i]));
    const double* b = &row_[i * row_width_];
    const std::size_t f = row_first_[i];
    for (std::size_t a = 0; a < row_width_; ++a)
      for (std::size_t c = 0; c <= a; ++c)
        factor_[(f + a) * nc + (f + c)] += b[a] * b[c] * inv_m;
  }
  // Cholesky, lower triangle. K is banded (a particle's row of B spans row_width_ cells), and so
  // is its factor: the loops stay within the band, where every other entry is 0.
  const std::size_t hb = row_width_ - 1;
  for (std::size_t j = 0; j < nc; ++j) {
    const std::size_t k0 = j > hb ? j - hb : 0;
    for (std::size_t k = k0; k < j; ++k)
      factor_[j * nc + j] -= factor_[j * nc + k] * factor_[j * nc + k];
    factor_[j * nc + j] = std::sqrt(factor_[j * nc + j]);
    for (std::size_t i = j + 1; i < std::min(nc, j + hb + 1); ++i) {
      double s = factor_[i * nc + j];
      for (std::size_t k = std::max(k0, i > hb ? i - hb : 0); k < j; ++k)
        s -= factor_[i * nc + k] * factor_[j * nc + k];
      factor_[i * nc + j] = s / factor_[j * nc + j];
    }
  }
}

void LiquidMomentum::add_pressure_forces(Particles& p, const std::vector<double>& drag_z_n) {
  const std::size_t n = p.size();
  std::fill(drag_.begin(), drag_.end(), 0.0);
  for (std::size_t i = 0; i < n; ++i)  // in slot order: the same sums on any thread count
    for (std::size_t m = 0; m < span_; ++m)
      drag_[std::min<std::size_t>(first_cell_[i] + m, cells_ - 1)] +=
          share_[i * span_ + m] * drag_z_n[i];
  smooth(drag_, smoothed_drag_);
  const double hydrostatic = s_.density_kg_m3 * s_.gravity_m_s2;
  for (std::size_t k = 0; k < cells_; ++k)
    gradient_[k] = hydrostatic + (smoothed_drag_[k] / volume_m3_[k] + convection_[k]) / eps_[k];
  smooth_transposed(gradient_, read_);
  force_z_.resize(n);
  parallel_for(n, [&](std::size_t i) {
    double g = 0.0;
    for (std::size_t m = 0; m < span_; ++m)
      g += share_[i * span_ + m] * read_[std::min<std::size_t>(first_cell_[i] + m, cells_ - 1)];
    force_z_[i] = sphere_volume(p.radius[i]) * g;  // −V_p ∂p/∂z
    p.fz[i] += force_z_[i];
  });
  std::fill(time_term_.begin(), time_term_.end(), 0.0);
  pressure_force_n_ = ordered_sum(n, [&](std::size_t i) { return force_z_[i]; });
}

void LiquidMomentum::add_time_term_forces(Particles& p, const std::vector<double>& added_mass_kg) {
  if (!s_.inertia) return;
  const std::size_t n = p.size(), nc = cells_;
  // r = Bᵀ m⁻¹ F, in slot order; then K y = r by the factor.
  std::fill(rhs_.begin(), rhs_.end(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = p.fz[i] / (p.mass[i] + (added_mass_kg.empty() ? 0.0 : added_mass_kg[i]));
    for (std::size_t m = 0; m < row_width_; ++m)
      rhs_[row_first_[i] + m] += row_[i * row_width_ + m] * a;
  }
  const std::size_t hb = row_width_ - 1;  // the factor's band (factorize)
  for (std::size_t j = 0; j < nc; ++j) {
    double s = rhs_[j];
    for (std::size_t k = j > hb ? j - hb : 0; k < j; ++k)
      s -= factor_[j * nc + k] * rhs_[k];
    rhs_[j] = s / factor_[j * nc + j];
  }
  for (std::size_t j = nc; j-- > 0;) {
    double s = rhs_[j];
    for (std::size_t k = j + 1; k < std::min(nc, j + hb + 1); ++k)
      s -= factor_[k * nc + j] * rhs_[k];
    rhs_[j] = s / factor_[j * nc + j];
  }
  if (force_z_.size() != n) force_z_.assign(n, 0.0);  // (no explicit part this step)
  // y is −(the time term's −∂p/∂z): ρ ∂q/∂t / ε = −y per cell, and −(B y)_i on particle i.
  for (std::size_t l = 0; l < nc; ++l) {
    time_term_[l] = -rhs_[l] * eps_[l];
    gradient_[l] -= rhs_[l];
  }
  parallel_for(n, [&](std::size_t i) {
    const double f = -row_dot(i, rhs_);
    force_z_[i] += f;
    p.fz[i] += f;
  });
  pressure_force_n_ = ordered_sum(n, [&](std::size_t i) { return force_z_[i]; });
}

std::vector<double> LiquidMomentum::inertia_n_m3() const {
  std::vector<double> out(cells_);
  for (std::size_t k = 0; k < cells_; ++k)
    out[k] = convection_[k] + time_term_[k];
  return out;
}

double LiquidMomentum::liquid_acceleration_at(std::size_t i) const {
  double a = 0.0;
  for (std::size_t m = 0; m < span_; ++m) {
    const std::size_t c = std::min<std::size_t>(first_cell_[i] + m, cells_ - 1);
    a += share_[i * span_ + m] * acceleration_[c];
  }
  return a;
}

double LiquidMomentum::dynamic_pressure_drop_pa() const {
  const double hydrostatic = s_.density_kg_m3 * s_.gravity_m_s2;
  return ordered_sum(cells_,
                     [&](std::size_t k) { return h_ * inside_[k] * (gradient_[k] - hydrostatic); });
}

double LiquidMomentum::inertia_force_n() const {
  return ordered_sum(
      cells_, [&](std::size_t k) { return volume_m3_[k] * (convection_[k] + time_term_[k]); });
}

double LiquidMomentum::inertia_force_on_particles_n() const {
  return ordered_sum(cells_, [&](std::size_t k) {
    return volume_m3_[k] * (1.0 - eps_[k]) * (convection_[k] + time_term_[k]) / eps_[k];
  });
}

namespace {
// Reorders `width` values per slot as the particle store was reordered.
template <class T>
void permute_rows(std::vector<T>& a, std::size_t width, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size() * width);
  for (std::size_t k = 0; k < order.size(); ++k)
    std::copy_n(a.begin() + static_cast<std::ptrdiff_t>(order[k] * width), width,
                out.begin() + static_cast<std::ptrdiff_t>(k * width));
  a.swap(out);
}
}  // namespace

void LiquidMomentum::reorder(const std::vector<std::uint32_t>& new_to_old) {
  permute_rows(first_cell_, 1, new_to_old);
  permute_rows(row_first_, 1, new_to_old);
  permute_rows(share_, span_, new_to_old);
  permute_rows(row_, row_width_, new_to_old);
}

void LiquidMomentum::save(ArchiveWriter& out) const {
  for (const auto* a : {&eps_, &q_, &u_, &convection_, &acceleration_, &time_term_, &gradient_,
                        &share_, &row_, &factor_})
    out.put(*a);
  out.put(first_cell_);
  out.put(row_first_);
  out.put(static_cast<std::uint64_t>(row_width_));
  out.put(pressure_force_n_);
}

void LiquidMomentum::load(ArchiveReader& in) {
  for (auto* a : {&eps_, &q_, &u_, &convection_, &acceleration_, &time_term_, &gradient_, &share_,
                  &row_, &factor_})
    in.get(*a);
  in.get(first_cell_);
  in.get(row_first_);
  std::uint64_t width = 0;
  in.get(width);
  row_width_ = static_cast<std::size_t>(width);
  in.get(pressure_force_n_);
  // Every size and index before anything walks them (a damaged checkpoint is refused).
  const bool sizes = eps_.size() == cells_ && q_.size() == cells_ && u_.size() == cells_ &&
                     convection_.size() == cells_ && acceleration_.size() == cells_ &&
                     time_term_.size() == cells_ && gradient_.size() == cells_ &&
                     factor_.size() == cells_ * cells_ && row_width_ >= 1 && row_width_ <= cells_ &&
                     row_first_.size() == first_cell_.size() &&
                     share_.size() / span_ == first_cell_.size() && share_.size() % span_ == 0 &&
                     row_.size() / row_width_ == row_first_.size() && row_.size() % row_width_ == 0;
  if (!sizes) in.fail("the liquid's momentum does not match the cells or the particles");
  for (std::size_t i = 0; i < first_cell_.size(); ++i)
    if (first_cell_[i] >= cells_ || row_first_[i] > cells_ - row_width_)
      in.fail("the liquid's momentum names a cell outside the column");
}

}  // namespace lfb
