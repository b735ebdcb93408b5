// The liquid's momentum on the axial cells (liquid_momentum.hpp, docs/theory.md §4.10): the
// pressure gradient it implies carries Archimedes' buoyancy, and the two phases exchange momentum
// without loss, whatever the drag, the smoothing and the particles' caps in the cells.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lfb/core/random.hpp"
#include "lfb/fluid/liquid_model.hpp"
#include "lfb/fluid/liquid_momentum.hpp"
#include "lfb/geometry/insertion.hpp"

namespace lfb {
namespace {

const Column kColumn{0.04, 0.48};
constexpr double kRho = 998.2, kG = 9.81;

double volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

LiquidMomentumSettings settings(double u_sf, double sigma_m) {
  return {u_sf, kRho, kG, sigma_m, true};
}

// A bed of 201 spheres in the lower part of the column, some of them pressed a little through
// the bottom: the caps must still give each particle its whole volume.
Particles bed() {
  Particles p = insert_random(Column{0.04, 0.15}, {201, 0.008, 2500, 7});
  p.z[0] = 0.003;
  return p;
}

// In still liquid with no drag, −∂p/∂z is ρ_L g everywhere and every particle feels exactly
// Archimedes' ρ_L g V_p: the smoothing moves the cells' content without making or losing any,
// on whole cells and on a grid shifted so that the end cells are cut (0.3 and 0.7 of a cell).
TEST(LiquidMomentum, StillLiquidGivesEveryParticleArchimedesBuoyancy) {
  for (double shift : {0.0, 0.3})
    for (double sigma : {0.0, 0.008, 0.02}) {
      Particles p = bed();
      AxialCells cells(kColumn, 0.012, shift);
      cells.update(p);
      LiquidMomentum m(settings(0.0, sigma), cells, 0.008);
      m.update_interval(p, cells);
      std::vector<double> fz(p.size(), 0.0);
      p.fz = fz;
      m.add_pressure_forces(p, std::vector<double>(p.size(), 0.0));
      for (std::size_t i = 0; i < p.size(); ++i)
        EXPECT_NEAR(p.fz[i], kRho * kG * volume(p.radius[i]), 1e-12 * kRho * kG * volume(0.004))
            << "shift " << shift << ", sigma " << sigma << ", particle " << i;
      EXPECT_NEAR(m.dynamic_pressure_drop_pa(), 0.0, 1e-9);
    }
}

// Summed over the column, the pressure force on the particles and on the liquid is A times the
// pressure drop: Σ V_cell (−∂p/∂z) = F_p + ρ_L g V_liquid + Σ drag + Σ V_cell ρ_L[inertia],
// to round-off, for a moving bed (solid flux, liquid inertia) and any drag, on whole cells and
// on a shifted grid (its cut end cells counted by their volume inside the column).
TEST(LiquidMomentum, ThePhasesExchangeMomentumWithoutLoss) {
  for (double shift : {0.0, 0.5})
    for (double sigma : {0.0, 0.008}) {
      Particles p = bed();
      CounterRng rng(3, RandomPurpose::test, 0, 0);
      for (std::size_t i = 0; i < p.size(); ++i)
        p.vz[i] = 0.05 * rng.normal();
      AxialCells cells(kColumn, 0.012, shift);
      cells.update(p);
      LiquidMomentum m(settings(0.2, sigma), cells, 0.008);
      m.update_interval(p, cells);
      for (std::size_t i = 0; i < p.size(); ++i)
        p.z[i] += 0.01 * p.vz[i];  // an interval later: the time term too
      cells.update(p);
      m.update_interval(p, cells);
      std::vector<double> drag(p.size());
      double drag_sum = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        drag[i] = 4e-3 * (1.0 + rng.normal());
        drag_sum += drag[i];
        p.fz[i] = 0.0;
      }
      m.add_pressure_forces(p, drag);
      double total = 0.0, liquid_volume = 0.0;
      for (std::size_t k = 0; k < cells.count(); ++k) {
        total += cells.cell_volume_m3(k) * m.pressure_gradient_pa_m()[k];
        liquid_volume += cells.cell_volume_m3(k) * m.liquid_fraction()[k];
      }
      const double exchanged = m.pressure_force_on_particles_n() + kRho * kG * liquid_volume +
                               drag_sum + m.inertia_force_n();
      EXPECT_NEAR(total, exchanged, 1e-12 * total) << "shift " << shift << ", sigma " << sigma;
      // The bed moves, so the liquid accelerates from cell to cell; over the column the inertia
      // sums to the solids' momentum change (none here) and the flux of pure liquid in and out.
      double largest = 0.0;
      for (double a : m.inertia_n_m3())
        largest = std::max(largest, std::abs(a));
      EXPECT_GT(largest, 1.0) << "N/m^3";
      EXPECT_NEAR(m.inertia_force_n(), 0.0, 1e-12);
    }
}

// The time term, implicit: a bed of one solid fraction ε_s from the bottom to the lid, pushed
// up by one force per particle, must push its liquid down through the same cross-sections
// (continuity), so that each particle accelerates as if it weighed m + ρ_L V ε_s/ε: the
// collective added mass of 1-D flow. Two spheres per 6 mm layer: every cell holds as much solid.
TEST(LiquidMomentum, AUniformBedPushedUniformlyCarriesItsLiquidsCollectiveMass) {
  Particles p;
  for (int layer = 0; layer < 80; ++layer)
    for (double x : {-0.01, 0.01})
      p.add(static_cast<std::int64_t>(p.size()), {x, 0.0, 0.003 + 0.006 * layer}, {}, 0.008, 2500);
  AxialCells cells(kColumn, 0.012);
  cells.update(p);
  for (double sigma : {0.0, 0.008}) {
    LiquidMomentum m(settings(0.0, sigma), cells, 0.008);
    m.update_interval(p, cells);
    m.factorize(p, {});
    const double push = 1e-3;  // N, on every particle
    for (std::size_t i = 0; i < p.size(); ++i)
      p.fz[i] = push;
    m.add_time_term_forces(p, {});
    const double eps_s = cells.solid_fraction(20), v = volume(0.004), mass = 2500 * v;
    const double expected = push * mass / (mass + kRho * v * eps_s / (1.0 - eps_s));
    for (std::size_t i = 0; i < p.size(); ++i)
      EXPECT_NEAR(p.fz[i], expected, 1e-7 * push) << "sigma " << sigma << ", particle " << i;
  }
}

// Zuber (1964): the added-mass coefficient 0.5 (1 + 2 ε_s)/(1 − ε_s), 0.5 for a lone sphere,
// carried by every particle at its seen solid fraction.
TEST(LiquidMomentum, AddedMassIsZubersAtTheSeenSolidFraction) {
  LiquidSettings s;
  s.enabled = true;
  s.terminal_velocity_m_s = 0.54;
  s.minimum_fluidization_velocity_m_s = 0.06;
  s.added_mass = AddedMass::zuber;
  Particles p = bed();
  LiquidModel model(s, kColumn, 0.008, 2500, kG, 1);
  model.update_interval(p, 0, 1e-5);
  ASSERT_EQ(model.added_mass_kg().size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double eps_s = std::min(model.seen_solid_fraction()[i], 1.0 - s.min_liquid_fraction);
    const double c = 0.5 * (1.0 + 2.0 * eps_s) / (1.0 - eps_s);
    EXPECT_NEAR(model.added_mass_kg()[i], c * kRho * volume(p.radius[i]), 1e-15);
  }
}

}  // namespace
}  // namespace lfb
