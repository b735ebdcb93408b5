// The liquid's momentum in whole runs of the paper's bed (docs/theory.md §4.10): the pressure drop
// it implies carries the fluidized bed, a fixed bed below u_mf has the pressure drop of the drag
// closure's packed limit, and the two forms of the particle force (Zhou et al. 2010, model A: drag
// plus −V_p ∂p/∂z; model B: drag over ε plus Archimedes) carry the same bed. Time step 1e-4 s
// (57 steps per contact, as the bed-expansion test).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "lfb/geometry/insertion.hpp"
#include "lfb/sim/bed_measurement.hpp"
#include "lfb/sim/simulation.hpp"
#include "support/cases.hpp"

namespace lfb {
namespace {

// The liquid of these tests: the axial kernel with the elastic force. The drag then reads the
// voidage from the cells' profile smoothed by the same S as the liquid's momentum, so that the two
// readings of one bed agree to the few percent the fixed bed's tolerance allows.
Case paper_case(double u_sf, BuoyancyDragFormulation form) {
  Case c;
  c.time.time_step_s = 1e-4;
  c.liquid.enabled = true;
  testing::pin_paper_constants(c.liquid);
  testing::pin_round2_default_liquid(c.liquid);
  c.liquid.superficial_velocity_m_s = u_sf;
  c.liquid.formulation = form;
  return c;
}

double buoyant_weight_n(const Case& c, std::size_t n) {
  const double d = c.particles.diameter_m;
  return static_cast<double>(n) * std::numbers::pi / 6.0 * d * d * d *
         (c.particles.density_kg_m3 - c.liquid.density_kg_m3) * c.gravity.acceleration_m_s2;
}

// A fluidized bed is carried by the liquid: A <Δp'> = W_b − <F_bottom − F_lid>, the dynamic
// pressure drop from the distributor to the lid. The side walls are frictionless (the paper's)
// and take no axial load; what remains is the bed's and the liquid's momentum change over the
// average, O(N m v / T), under 0.1% of W_b over 20 s. The 0.5% is the tolerance.
TEST(LiquidMomentumRun, FluidizedBedPressureDropCarriesTheBuoyantWeight) {
  for (double u_sf : {0.12, 0.20, 0.28}) {
    const Case c = paper_case(u_sf, BuoyancyDragFormulation::pressure_gradient);
    Simulation sim(c, insert_random(c.column, {201, 0.008, 2500.0, 3}));
    sim.advance_to(3.0);
    const double area = c.column.cross_section_m2();
    double lift = 0.0, walls = 0.0;
    std::size_t steps = 0;
    while (sim.time_s() < 23.0 - 1e-9) {
      sim.step();
      lift += area * sim.liquid()->momentum()->dynamic_pressure_drop_pa();
      const WallForceTotals w = sim.wall_force_totals();
      walls += w.bottom_n - w.lid_n;
      ++steps;
    }
    const double w_b = buoyant_weight_n(c, 201), n = static_cast<double>(steps);
    EXPECT_NEAR(lift / n, w_b - walls / n, 0.005 * w_b) << "u_sf = " << u_sf;
    std::printf("u_sf %.2f m/s: A <dp'> = %.5f N, W_b - <F_walls> = %.5f N (W_b %.5f N)\n", u_sf,
                lift / n, w_b - walls / n, w_b);
  }
}

// Model B has no pressure field of its own; the liquid's momentum without its inertia makes the
// interphase force on the bed (drag over ε and the elastic force: LiquidModel::
// interphase_force_z_n, timeseries.csv's pressure_drop_pa) the column's A Δp', and it carries the
// bed as model A's does. Sampled every 100 steps over 10 s; 0.5% as above (measured: 0.007% on
// the default case's 10 s run, 3-10 s).
TEST(LiquidMomentumRun, ModelBsInterphaseForceCarriesTheBuoyantWeight) {
  const Case c = paper_case(0.20, BuoyancyDragFormulation::consistent);
  Simulation sim(c, insert_random(c.column, {201, 0.008, 2500.0, 3}));
  sim.advance_to(3.0);
  double lift = 0.0, walls = 0.0;
  std::size_t samples = 0;
  while (sim.time_s() < 13.0 - 1e-9) {
    sim.advance_to(sim.time_s() + 0.01);
    lift += sim.liquid()->interphase_force_z_n(sim.particles());
    const WallForceTotals w = sim.wall_force_totals();
    walls += w.bottom_n - w.lid_n;
    ++samples;
  }
  const double w_b = buoyant_weight_n(c, 201), n = static_cast<double>(samples);
  EXPECT_NEAR(lift / n, w_b - walls / n, 0.005 * w_b);
  std::printf("model B: <interphase> = %.5f N, W_b - <F_walls> = %.5f N (W_b %.5f N)\n", lift / n,
              w_b - walls / n, w_b);
}

// Below minimum fluidization the bed rests on the distributor and the liquid flows through it.
// Its pressure drop is the drag closure's in the packed bed, Σ_i F(ε_i)/ε_i over the column's
// area at each particle's seen voidage ε_i; 5%: the liquid's momentum reads the voidage on the
// cells (smoothed by S), the drag at the particle (the axial kernel), and F/ε goes as about
// ε^-4.7 in a packed bed, so the two readings of one bed differ by a few percent at its surface
// and its bottom layer. At rest the bottom carries the rest of the buoyant weight, to round-off
// in the mean (0.5%: the bed still creeps).
TEST(LiquidMomentumRun, FixedBedBelowMinimumFluidizationHasThePackedDropOfTheClosure) {
  const double u_sf = 0.03;  // half of u_mf (0.06 m/s, Table 1)
  Case c = paper_case(u_sf, BuoyancyDragFormulation::pressure_gradient);
  c.liquid.fluctuations = FluctuationProcess::off;
  c.liquid.elastic_force = ElasticForceChoice::off;  // the closure's drag alone
  Simulation sim(c, insert_random(c.column, {201, 0.008, 2500.0, 3}));
  sim.advance_to(3.0);
  const LiquidModel& liquid = *sim.liquid();
  double packed = 0.0;
  for (double eps_s : liquid.seen_solid_fraction())
    packed += liquid.drag_on_resting_particle(std::max(1.0 - eps_s, 0.38)).z;  // F/ε, clamped
  const double drop = c.column.cross_section_m2() * liquid.momentum()->dynamic_pressure_drop_pa();
  const double bottom = sim.wall_force_totals().bottom_n, w_b = buoyant_weight_n(c, 201);
  EXPECT_NEAR(drop, packed, 0.05 * packed);
  EXPECT_NEAR(bottom, w_b - drop, 0.005 * w_b) << "the bed rests on the distributor";
  std::printf(
      "fixed bed at %.2f m/s: A dp' = %.5f N, packed limit %.5f N, bottom %.5f N, "
      "W_b %.5f N\n",
      u_sf, drop, packed, bottom, w_b);
}

struct BedStatistics {
  Estimate solid_fraction, temperature, pressure;
  double inertia_rms_n = 0.0;  // the liquid's inertia the particles feel (model A), rms
};

BedStatistics run_bed(BuoyancyDragFormulation form) {
  const Case c = paper_case(0.20, form);
  Simulation sim(c, insert_random(c.column, {201, 0.008, 2500.0, 5}));
  sim.advance_to(5.0);
  BedMeasurement meter(sim, 0.01);
  double inertia2 = 0.0;
  std::size_t samples = 0;
  while (sim.time_s() < 45.0 - 1e-9) {
    sim.step();
    meter.observe(sim);
    if (const LiquidMomentum* m = sim.liquid()->momentum(); m && sim.step_index() % 100 == 0) {
      inertia2 += std::pow(m->inertia_force_on_particles_n(), 2);
      ++samples;
    }
  }
  const BedReport r = meter.report();
  return {r.solid_fraction, r.granular_temperature_m2_s2, r.pressure_direct_pa,
          samples > 0 ? std::sqrt(inertia2 / static_cast<double>(samples)) : 0.0};
}

// Models A and B share the mean force of every cell (Zhou et al. 2010: B is A with the liquid's
// acceleration dropped and the cell's pressure gradient handed to each particle in proportion
// to its own drag): the paper's bed at 0.20 m/s, 40 s each, has one solid fraction, to 1% (a fifth
// of the 5% that docs/validation.md calls agreement with Richardson-Zaki). They differ in how a
// particle's own slip, its u' included, carries the pressure share: B divides each particle's
// drag by ε, so its fluctuating drag is 1/ε stronger and the bed more agitated (docs/theory.md
// §4.9 gives the numbers). The inertia that A adds stays under 2% of the bed's weight.
TEST(LiquidMomentumRun, ModelsAAndBCarryTheSameBed) {
  const BedStatistics a = run_bed(BuoyancyDragFormulation::pressure_gradient);
  const BedStatistics b = run_bed(BuoyancyDragFormulation::consistent);
  auto show = [](const Estimate& x, const Estimate& y, const char* what) {
    std::printf("%s: A %.5g +- %.2g, B %.5g +- %.2g\n", what, x.mean, x.standard_error, y.mean,
                y.standard_error);
  };
  show(a.solid_fraction, b.solid_fraction, "solid fraction");
  show(a.temperature, b.temperature, "granular temperature m2/s2");
  show(a.pressure, b.pressure, "direct wall pressure Pa");
  EXPECT_NEAR(a.solid_fraction.mean, b.solid_fraction.mean, 0.01 * b.solid_fraction.mean);
  EXPECT_LT(a.temperature.mean, b.temperature.mean) << "B's fluctuating drag is 1/eps stronger";
  const double w_b = buoyant_weight_n(paper_case(0.2, BuoyancyDragFormulation::consistent), 201);
  std::printf("inertia felt by the particles (model A): rms %.4g N, %.2f%% of W_b\n",
              a.inertia_rms_n, 100.0 * a.inertia_rms_n / w_b);
  EXPECT_GT(a.inertia_rms_n, 0.0);
  EXPECT_LT(a.inertia_rms_n, 0.02 * w_b);
}

}  // namespace
}  // namespace lfb
