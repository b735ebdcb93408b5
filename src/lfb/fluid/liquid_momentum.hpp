#pragma once
// The liquid's momentum on the axial cells (docs/theory.md §4.10): the volume-averaged balance of
// Anderson and Jackson (1967), in one dimension, in the form Zhou et al. (2010) call model A,
//   ρ_L [∂(ε u)/∂t + ∂(ε u²)/∂z] = −ε ∂p/∂z − f_d − ε ρ_L g,
// with ε u = q = u_sf − j_s from the continuity of both phases and f_d the drag of the cell's
// particles per unit volume. Solved for the pressure gradient of every cell, it gives each
// particle the force −V_p ∂p/∂z beside its drag. The cells' solid fraction, the solid flux and
// the drag are smoothed along z by one column-stochastic Gaussian S (σ_ε, images in the bottom and
// the lid), and a particle reads the gradient through Sᵀ and its caps in the cells, so that the
// pressure force on the particles and the one on the liquid add up to −A Δp exactly: the two
// phases exchange momentum without loss (Newton's third law between the phases).
//
// The time term, ρ_L ∂q/∂t = −ρ_L ∂j_s/∂t, is the particles' own acceleration seen through the
// liquid they push: a collective added mass M_ij = (ρ_L/V) Σ_l B_il B_jl / ε_l, B_il = V_i Σ_k
// C_ik S_lk (C_ik the share of particle i in cell k). Taken explicitly from the last interval's
// change it feeds the particles' velocity change back one interval late and grows without bound
// in a packed bed; it is solved implicitly instead, (m + M) a = F, by the Woodbury identity on the
// cells: a = m⁻¹(F − B y), (V E/ρ_L + Bᵀ m⁻¹ B) y = Bᵀ m⁻¹ F, one Cholesky factor per interval.
//
// On a shifted grid (docs/artefact_flag.md) the end cells are cut by the bottom and the lid. S
// then smooths volumes, each target's Gaussian weight times its part of a whole cell, and every
// cell's fraction is its smoothed volume over its own: the exchange stays exact. On whole cells
// these factors are exactly 1 and the arithmetic is that of the unshifted grid.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lfb/core/archive.hpp"
#include "lfb/core/particles.hpp"
#include "lfb/geometry/axial_cells.hpp"

namespace lfb {

struct LiquidMomentumSettings {
  double superficial_velocity_m_s = 0.0;  // u_sf
  double density_kg_m3 = 0.0;             // ρ_L
  double gravity_m_s2 = 0.0;  // g in the hydrostatic part (0 without Archimedes buoyancy)
  double sigma_m = 0.0;       // σ_ε of the smoothing along z (0: the cells as they are)
  bool inertia = true;        // the time and convective terms
};

class LiquidMomentum {
 public:
  LiquidMomentum(const LiquidMomentumSettings& s, const AxialCells& cells, double max_diameter_m);

  /// Every updating interval: the cells' liquid fraction and flux, the convective term and
  /// acceleration from them, each particle's share of every cell (its caps) and its row of B.
  void update_interval(const Particles& p, const AxialCells& cells);
  /// After update_interval, with the particles' added mass per slot (empty: none) [kg]: the
  /// factor of the implicit time term for this interval.
  void factorize(const Particles& p, const std::vector<double>& added_mass_kg);
  /// Every step: the pressure gradient of the cells from the particles' axial drag (one per
  /// slot, force on the particle [N]) and the convective term, its force −V_p ∂p/∂z added to p.fz.
  void add_pressure_forces(Particles& p, const std::vector<double>& drag_z_n);
  /// Every step, once p.fz holds every other force: the time term's pressure force, implicit
  /// (the forces become those that give (m + M) a = F).
  void add_time_term_forces(Particles& p, const std::vector<double>& added_mass_kg);
  /// The liquid's convective acceleration u ∂u/∂z at the height of slot i [m/s²] (added mass;
  /// the local ∂u/∂t is the particles' own acceleration again and is left out, docs/theory.md).
  double liquid_acceleration_at(std::size_t i) const;
  /// Follows a reordering of the particle store (new slot k held old slot new_to_old[k]).
  void reorder(const std::vector<std::uint32_t>& new_to_old);
  void save(ArchiveWriter& out) const;
  void load(ArchiveReader& in);

  /// −∂p/∂z of every cell at the last step [Pa/m] (the hydrostatic part included).
  const std::vector<double>& pressure_gradient_pa_m() const { return gradient_; }
  /// The liquid's inertia per unit volume of every cell at the last step,
  /// ρ_L [∂q/∂t + ∂(q²/ε)/∂z] [N/m³].
  std::vector<double> inertia_n_m3() const;
  /// Smoothed liquid fraction of every cell.
  const std::vector<double>& liquid_fraction() const { return eps_; }
  /// The pressure drop from the bottom to the lid less the hydrostatic one, Σ h (−∂p/∂z − ρ_L g)
  /// at the last step [Pa].
  double dynamic_pressure_drop_pa() const;
  /// The pressure force on all particles at the last step [N], upward.
  double pressure_force_on_particles_n() const { return pressure_force_n_; }
  /// The liquid's inertia integrated over the column, Σ V_cell (ρ_L [...]) [N].
  double inertia_force_n() const;
  /// The share of the liquid's inertia the particles feel, Σ V_cell ε_s ρ_L[...]/ε [N]: what the
  /// pressure-gradient form (model A) adds to the drag over ε with Archimedes (model B).
  double inertia_force_on_particles_n() const;

 private:
  /// The column-stochastic smoothing: out_k = Σ_j S_kj in_j (transpose: out_j = Σ_k S_kj in_k).
  void smooth(const std::vector<double>& in, std::vector<double>& out) const;
  void smooth_transposed(const std::vector<double>& in, std::vector<double>& out) const;
  /// A per-volume profile (a fraction, a flux) smoothed as the volumes it stands for: on a
  /// shifted grid each cut cell by its part of a whole cell.
  void smooth_per_volume(const std::vector<double>& in, std::vector<double>& out) const;
  void build_smoothing(double sigma_m);
  void update_caps(const Particles& p);
  void update_convection(const AxialCells& cells);
  /// Σ_l B_il v_l for slot i (v per cell).
  double row_dot(std::size_t i, const std::vector<double>& v) const;

  LiquidMomentumSettings s_;
  std::size_t cells_ = 0;
  AxialGrid grid_;
  double h_ = 0.0;
  std::vector<double> volume_m3_;  // each cell's volume inside the column
  std::vector<double> inside_;     // its share of a whole cell (1 but for cut end cells)
  std::size_t span_ = 1;           // most cells one particle reaches
  // S by source cell j: targets [lo_[j], lo_[j] + width_[j]), weights from weight_[j * band_].
  std::vector<std::uint32_t> lo_, width_;
  std::vector<double> weight_;
  std::size_t band_ = 1;
  // Per cell: liquid fraction, its flux q and velocity u, the convective term ρ ∂(q²/ε)/∂z, the
  // convective acceleration, and per step the drag, the time term, −∂p/∂z and Sᵀ of it.
  std::vector<double> eps_, q_, u_, convection_, acceleration_;
  std::vector<double> drag_, smoothed_drag_, time_term_, gradient_, read_, rhs_;
  // Per slot: the first cell it reaches and its volume's share of each of span_ cells; the first
  // cell of its row of B and the row (row_width_ values).
  std::vector<std::uint32_t> first_cell_, row_first_;
  std::vector<double> share_, row_;
  std::size_t row_width_ = 1;
  std::vector<double> factor_;   // Cholesky factor of V E/ρ + Bᵀ m⁻¹ B, cells × cells, lower
  std::vector<double> force_z_;  // per slot, the last step's pressure force [N]
  double pressure_force_n_ = 0.0;
};

}  // namespace lfb
