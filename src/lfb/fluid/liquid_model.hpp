#pragma once
// The liquid of the paper (Secs. 2-3.1; docs/theory.md §4): Archimedes buoyancy (Eq. 8), drag from
// the slip against a liquid velocity u = ū + u' (Eq. 10) whose mean is (u_sf − j_s)/ε_L, the 1-D
// continuity of both phases with j_s the local solid volume flux (lfb's default), or the
// interstitial velocity u_sf/ε_L of Eq. 11, ε_L the voidage the particle sees, and whose
// fluctuation u' is Gaussian with the strength of Eqs. 13-16. Every updating interval the voidage
// and the fluctuation strength are refreshed; every step the drag is recomputed from the current
// slip.

#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "lfb/core/particles.hpp"
#include "lfb/correlations/drag_coefficient.hpp"
#include "lfb/correlations/liquid_fluctuation.hpp"
#include "lfb/fluid/drag.hpp"
#include "lfb/fluid/elastic_force.hpp"
#include "lfb/fluid/liquid_momentum.hpp"
#include "lfb/fluid/voidage_model.hpp"
#include "lfb/geometry/axial_cells.hpp"
#include "lfb/geometry/column.hpp"

namespace lfb {

enum class DragClosure { di_felice, wen_yu, beetstra, tang };
/// How drag meets buoyancy (docs/theory.md §4.4, §4.10; Zhou et al. 2010): `consistent`, their
/// model B, divides the closure's force by ε_L and adds Archimedes buoyancy (Di Felice fitted it
/// without the pressure-gradient force); `pressure_gradient`, their model A, adds to the closure's
/// force the force −V_p ∂p/∂z of the liquid's momentum on the axial cells (liquid_momentum.hpp);
/// `paper_literal` is Eqs. 7-8.
enum class BuoyancyDragFormulation { consistent, paper_literal, pressure_gradient };
/// The added mass of a particle accelerating relative to the liquid: none, or Zuber's (1964)
/// coefficient 0.5 (1 + 2 ε_s) / (1 − ε_s), carried as an effective mass (docs/theory.md §4.10).
enum class AddedMass { none, zuber };
/// The slip the pressure-gradient share of model B's drag over ε, (1/ε − 1) F, is computed from:
/// the whole slip, the fluctuation u' included (`whole`), or the mean liquid's only (`mean`): in
/// model A that share is the cell's mean drag, in which the particles' u' average out
/// (docs/theory.md §4.10).
enum class PressureShareSlip { whole, mean };
/// How the radially resolved cells share the liquid's flux: alike in every ring (`even`), or so
/// that every ring of a cell has one pressure gradient (`equal_pressure_gradient`: a looser ring
/// carries more; ring_flux_split.hpp, docs/theory.md §4.11).
enum class RingFlux { even, equal_pressure_gradient };
/// The time structure of u' (docs/theory.md §4.6, §4.9).
enum class FluctuationProcess { ornstein_uhlenbeck, redraw, off };
enum class VoidageChoice { own_cell, axial_kernel, particle_kernel, ring_cells };
/// When the drag's coefficient follows the slip (docs/theory.md §4.4): `every_step` (lfb's default)
/// or, the paper's wording, once per updating interval (the force then scales as |w| w in between).
enum class DragCoefficientUpdate { every_step, interval };
/// The liquid's mean axial velocity at a particle: `interstitial` is Eq. 11, u_sf/ε_L;
/// `volume_flux` keeps the volume flux of both phases through every cross-section at u_sf (1-D
/// continuity), so the liquid's is u_sf − j_s with j_s the local solid volume flux, and
/// ū_z = (u_sf − j_s)/ε_L. The two agree where the solids have no net flux.
enum class MeanLiquidVelocity { interstitial, volume_flux };
/// A force from the voidage gradient on the solids: Foscolo and Gibilaro's elastic force
/// (elastic_force.hpp; lfb's default, docs/theory.md §4.7) or none (the paper).
enum class ElasticForceChoice { off, foscolo_gibilaro };

struct LiquidSettings {
  bool enabled = false;
  double superficial_velocity_m_s = 0.20;  // u_sf
  double density_kg_m3 = 998.2;            // ρ_L, water at 20 °C
  double viscosity_pa_s = 1.002e-3;        // μ
  /// v_t to calibrate C_d0 to [m/s] (Table 1: 0.54); empty ("auto"): no calibration, v_t is the
  /// closure's own free fall for these particles and this liquid.
  std::optional<double> terminal_velocity_m_s;
  /// u_mf of Eq. 15 [m/s] (Table 1: 0.06); empty ("auto"): Wen-Yu's for these particles and liquid.
  std::optional<double> minimum_fluidization_velocity_m_s;
  DragClosure drag = DragClosure::di_felice;
  DragCoefficientUpdate drag_coefficient_update = DragCoefficientUpdate::every_step;
  MeanLiquidVelocity mean_velocity = MeanLiquidVelocity::volume_flux;  // docs/validation.md
  BuoyancyDragFormulation formulation = BuoyancyDragFormulation::consistent;
  /// With `pressure_gradient`: the liquid's inertia (time and convective terms) in its momentum.
  bool liquid_inertia = true;
  AddedMass added_mass = AddedMass::none;
  PressureShareSlip pressure_share_slip = PressureShareSlip::whole;
  ElasticForceChoice elastic_force = ElasticForceChoice::off;  // docs/validation.md
  double elastic_coefficient = FoscoloGibilaroElasticForce::kPaperCoefficient;  // C
  /// The elastic force acts: chosen, with a coefficient above 0.
  bool elastic_force_on() const {
    return elastic_force == ElasticForceChoice::foscolo_gibilaro && elastic_coefficient > 0.0;
  }
  FluctuationProcess fluctuations = FluctuationProcess::ornstein_uhlenbeck;
  /// The Ornstein-Uhlenbeck u' advanced exactly over this many steps at every n-th step and held
  /// between (docs/theory.md §4.6): the same process at the update times, fewer draws.
  int fluctuation_update_steps = 1;
  bool buoyancy_on = true;
  bool drag_on = true;
  double update_interval_s = 0.01;
  double cell_height_m = 0.012;
  double cell_shift_fraction = 0.0;  // the cells' faces at (k − s) Δz (docs/artefact_flag.md)
  VoidageChoice voidage = VoidageChoice::particle_kernel;  // docs/validation.md
  double voidage_sigma_m = 0.008;  // σ_ε of the axial kernel, σ₃ of the 3-D kernel (1 d)
  int voidage_rings = 2;           // equal-area rings of the ring cells
  RingFlux ring_flux = RingFlux::even;
  double turbulence_length_m = 0.008;  // l of Eq. 13 (d)
  DurisDenominator duris_denominator = DurisDenominator::terminal_velocity;
  AnisotropyReading anisotropy = AnisotropyReading::three_dimensional_total;
  double axial_to_radial_ratio = kReddyAxialToRadialRatio;
  double min_liquid_fraction = 0.38;  // clamp of ε_L in Eq. 11 and the drag
};

/// Derived constants of a liquid model, printed at start-up and by `lfb check`.
struct LiquidConstants {
  double cd_factor = 1.0;              // calibration of C_d0 (1: none)
  double terminal_velocity_m_s = 0.0;  // v_t of the (calibrated) closure
  double terminal_reynolds_number = 0.0;
  double relaxation_time_s = 0.0;                  // τ_p, Eq. 14
  double free_fall_terminal_velocity_m_s = 0.0;    // v_t of the closure itself (factor 1)
  double minimum_fluidization_velocity_m_s = 0.0;  // u_mf of Eq. 15: the given one or Wen-Yu's
  double wen_yu_minimum_fluidization_velocity_m_s = 0.0;
};

/// The constants of the liquid of `s` for spheres of diameter d [m] and density ρ_p [kg/m³]
/// under gravity g [m/s²]: the calibration of docs/theory.md §4.5 (none with "auto"), the v_t it
/// gives, τ_p and the u_mf of Eq. 15. Needs ρ_p > ρ_L and g > 0 (validate() refuses the others).
/// free_fall_terminal_velocity_m_s is NaN where the closure balances no free fall (Tang's at high
/// Ar); with "auto" that throws InputError naming liquid.terminal_velocity_m_s.
LiquidConstants liquid_constants(const LiquidSettings& s, double diameter_m,
                                 double particle_density_kg_m3, double gravity_m_s2);

class LiquidModel {
 public:
  LiquidModel(const LiquidSettings& s, const Column& column, double diameter_m,
              double particle_density_kg_m3, double gravity_m_s2, std::uint64_t seed);

  /// Refreshes the voidage each particle sees and its fluctuation strength (the updating
  /// interval), and with `redraw` draws u' afresh. `interval` numbers the interval; dt_s is the
  /// time step the Ornstein-Uhlenbeck process will be advanced by.
  void update_interval(const Particles& p, std::uint64_t interval, double dt_s);
  /// Advances the Ornstein-Uhlenbeck fluctuation over one step (step numbers the step).
  void advance(const Particles& p, std::uint64_t step);
  /// Adds buoyancy and drag to p.f (and with `pressure_gradient` the liquid's pressure force, with
  /// added mass its part that follows the liquid's acceleration).
  void add_forces(Particles& p);
  /// Added mass of each slot [kg] (empty without added mass), refreshed every interval.
  const std::vector<double>& added_mass_kg() const { return added_mass_kg_; }
  /// The liquid's momentum on the cells (null unless `pressure_gradient` or added mass).
  const LiquidMomentum* momentum() const { return momentum_.get(); }
  /// The liquid's force on all particles beyond Archimedes' [N], upward: the drag as the
  /// formulation applies it and the elastic force, with the particles' state as given (at an
  /// output, their velocities at the output's instant; the step used them half a step before).
  /// Without the liquid's inertia its momentum gives A Δp' = this (docs/theory.md §4.10); model
  /// A's own Δp' is momentum()->dynamic_pressure_drop_pa().
  double interphase_force_z_n(const Particles& p) const;
  /// Drag on a particle at rest in liquid of fraction ε (not clamped), no fluctuation.
  Vec3 drag_on_resting_particle(double liquid_fraction) const;
  /// Follows a reordering of the particle store (new slot k held old slot new_to_old[k]).
  void reorder(const std::vector<std::uint32_t>& new_to_old);
  /// What the model holds between intervals (the voidage seen, u', the fluctuation strengths),
  /// for checkpoints; the constants come again from the settings.
  void save(ArchiveWriter& out) const;
  void load(ArchiveReader& in);

  const LiquidSettings& settings() const { return s_; }
  const LiquidConstants& constants() const { return constants_; }
  /// Eqs. 13-16 with this model's v_t, Re_t, u_mf, τ_p and l: u_rms(u_sf, ε_s).
  const LiquidFluctuation& fluctuation() const { return fluctuation_; }
  const AxialCells& cells() const { return cells_; }
  /// Solid fraction each particle sees (before the clamp), per slot.
  const std::vector<double>& seen_solid_fraction() const { return seen_; }
  /// Liquid velocity fluctuation per slot [m/s].
  const std::vector<double>& fluctuation_x() const { return ux_; }
  const std::vector<double>& fluctuation_y() const { return uy_; }
  const std::vector<double>& fluctuation_z() const { return uz_; }
  const std::vector<double>& sigma_z() const { return sz_; }
  /// σ_x = σ_y per slot (equal to σ_r in the default anisotropy reading).
  const std::vector<double>& sigma_x() const { return sx_; }

 private:
  double liquid_fraction(std::size_t i) const;
  Vec3 slip(const Particles& p, std::size_t i, double eps) const;
  /// What add_forces does with the closure's force: divide it by ε (model B), add Archimedes'
  /// buoyancy, keep its z-component for the liquid's momentum (model A).
  struct ForceForm {
    bool divide = true;
    bool archimedes = true;
    double* drag_z = nullptr;
  };
  ForceForm force_form();
  /// add_forces for the Di Felice closure updated every step, in blocks of its lanes (kRecord:
  /// the drag's z-component kept in form.drag_z).
  template <bool kRecord>
  void add_di_felice_forces(Particles& p, const DiFeliceDrag& closure, const ForceForm& form) const;
  /// add_forces for every other closure and reading, one particle at a time.
  template <class Closure>
  void add_closure_forces(Particles& p, const Closure& closure, const ForceForm& form) const;
  /// The drag on particle i as the formulation applies it (over ε with `divide`, the pressure
  /// share's slip as chosen), without Archimedes and the elastic force [N].
  template <class Closure>
  Vec3 interphase_force(const Particles& p, std::size_t i, const Closure& closure,
                        bool divide) const;
  /// Zuber's added mass of each slot and its force m_a Du/Dt, from the seen solid fraction.
  void update_added_mass(const Particles& p);
  /// liquid_flux_ from the split of the flux between the rings (RingFlux::equal_pressure_gradient).
  void split_ring_flux(const Particles& p);

  LiquidSettings s_;
  LiquidConstants constants_;
  double buoyancy_per_volume_ = 0.0;  // ρ_L g [N/m³], upward
  /// The Archimedes part of Eq. 8 on a sphere of the given radius [N], upward.
  double buoyancy_n(double radius_m) const {
    return buoyancy_per_volume_ * (4.0 / 3.0 * std::numbers::pi) * radius_m * radius_m * radius_m;
  }
  double diameter_m_ = 0.0;
  std::uint64_t seed_;
  AxialCells cells_;
  std::unique_ptr<VoidageModel> voidage_;
  /// The ring cells when the liquid's flux is split between them (else null; voidage_ owns them).
  const RingCellsVoidage* split_rings_ = nullptr;
  LiquidFluctuation fluctuation_;
  /// Calls f with the drag closure of the settings (chosen once, outside the particle loop).
  template <class F>
  decltype(auto) with_closure(F&& f) const {
    switch (s_.drag) {
      case DragClosure::wen_yu:
        return f(wen_yu_);
      case DragClosure::beetstra:
        return f(beetstra_);
      case DragClosure::tang:
        return f(tang_);
      case DragClosure::di_felice:
        break;
    }
    return f(di_felice_);
  }

  DiFeliceDrag di_felice_;
  WenYuDrag wen_yu_;
  BeetstraDrag beetstra_;
  TangDrag tang_;
  // Per slot: seen solid fraction, fluctuation strengths, OU decay per step, ln ε_L, u', and with
  // the interval reading the frozen drag factor K = |F| / |w|² [kg/m].
  std::vector<double> seen_, sx_, sz_, decay_, log_eps_, ux_, uy_, uz_, frozen_;
  /// Per slot with `volume_flux`: the liquid's superficial velocity at the particle, u_sf − j_s
  /// [m/s]; empty with Eq. 11 (the slip then takes u_sf, and the step loop one stream less).
  std::vector<double> liquid_flux_;
  /// The elastic force (null when off) and its z-component per slot [N], held over the interval.
  std::unique_ptr<FoscoloGibilaroElasticForce> elastic_;
  std::vector<double> elastic_fz_;
  /// The liquid's momentum (model A, added mass), the drag's z-component per slot for it [N],
  /// and per slot the added mass [kg] and its force m_a Du/Dt [N], held over the interval.
  std::unique_ptr<LiquidMomentum> momentum_;
  std::vector<double> drag_z_, added_mass_kg_, added_mass_fz_;
};

}  // namespace lfb
