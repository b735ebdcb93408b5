// Foscolo and Gibilaro's elastic force (docs/theory.md §4.4): −C g d (ρ_p − ρ_L) V_p ∂ε_s/∂z on
// every particle, from the gradient of the cross-section's solid fraction; none in a uniform bed.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lfb/fluid/elastic_force.hpp"
#include "lfb/fluid/liquid_model.hpp"
#include "support/cases.hpp"

namespace lfb {

namespace {

constexpr double kD = 0.008, kRhoP = 2500.0, kRhoL = 998.2, kG = 9.81;
const double kVp = std::numbers::pi / 6.0 * kD * kD * kD;

// A column of four 12 mm cells with `per_cell[k]` spheres at the centre height of cell k, each
// wholly inside its cell, so the cell profile is exactly per_cell[k] V_p / (A h).
Particles stacked(const std::vector<int>& per_cell) {
  const double spots[4][2] = {{0.009, 0.0}, {-0.009, 0.0}, {0.0, 0.009}, {0.0, -0.009}};
  Particles p;
  std::int64_t id = 0;
  for (std::size_t k = 0; k < per_cell.size(); ++k)
    for (int j = 0; j < per_cell[k]; ++j, ++id)
      p.add(id, {spots[j][0], spots[j][1], 0.012 * (static_cast<double>(k) + 0.5)}, {}, kD, kRhoP);
  return p;
}

}  // namespace

TEST(FoscoloGibilaroElasticForce, GradientOfALinearProfileIsItsSlopeInsideAndNoneAtTheEnds) {
  const std::vector<double> ramp = {0.1, 0.2, 0.3, 0.4, 0.5};
  const auto g = FoscoloGibilaroElasticForce::gradient(ramp, 0.012);
  ASSERT_EQ(g.size(), ramp.size());
  for (std::size_t k = 1; k + 1 < g.size(); ++k)
    EXPECT_NEAR(g[k], 0.1 / 0.012, 1e-9);
  EXPECT_EQ(g.front(), 0.0);
  EXPECT_EQ(g.back(), 0.0);
}

// Solids denser upwards (1, 2, 3, 4 spheres per cell): the force pushes a particle down, towards
// the dilute side, with C g d (ρ_p − ρ_L) V_p times the slope V_p / (A h²).
TEST(FoscoloGibilaroElasticForce, PushesTheSolidsDownAGradientWithTheModulusOfTheCriterion) {
  const Column column{0.04, 0.048};
  AxialCells cells(column, 0.012);
  const Particles p = stacked({1, 2, 3, 4});
  cells.update(p);
  const double area = std::numbers::pi * 0.02 * 0.02, h = 0.012;
  ASSERT_NEAR(cells.solid_fraction(2), 3 * kVp / (area * h), 1e-12);
  const FoscoloGibilaroElasticForce elastic(3.2, kRhoP - kRhoL, kG, 0.0);  // σ = 0: the cells
  std::vector<double> fz;
  elastic.update(p, cells, fz);
  ASSERT_EQ(fz.size(), p.size());
  const double expected = -3.2 * kG * kD * (kRhoP - kRhoL) * kVp * kVp / (area * h * h);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.z[i];
    if (z > h && z < 3 * h)  // cells 1 and 2: the interior
      EXPECT_NEAR(fz[i], expected, 1e-12 * std::abs(expected)) << "z = " << z;
    else  // the end cells take none
      EXPECT_EQ(fz[i], 0.0) << "z = " << z;
  }
}

TEST(FoscoloGibilaroElasticForce, VanishesInAUniformBedWhateverTheSmoothing) {
  const Column column{0.04, 0.048};
  AxialCells cells(column, 0.012);
  const Particles p = stacked({2, 2, 2, 2});
  cells.update(p);
  const double weight = (kRhoP - kRhoL) * kG * kVp;
  for (double sigma : {0.0, 0.008, 0.016}) {
    const FoscoloGibilaroElasticForce elastic(3.2, kRhoP - kRhoL, kG, sigma);
    std::vector<double> fz;
    elastic.update(p, cells, fz);
    for (double f : fz)
      EXPECT_NEAR(f, 0.0, 1e-12 * weight) << "sigma = " << sigma;
  }
}

// The liquid model adds it with the drag (default on), and `elastic_force = off` takes it out:
// the difference of the two models' forces on the same stratified particles is the force itself.
TEST(FoscoloGibilaroElasticForce, IsPartOfTheLiquidsForceUnlessSwitchedOff) {
  const Column column{0.04, 0.048};
  const Particles stratified = stacked({1, 2, 3, 4});
  LiquidSettings s;
  s.enabled = true;
  s.superficial_velocity_m_s = 0.2;
  testing::pin_paper_constants(s);
  s.fluctuations = FluctuationProcess::off;
  s.voidage = VoidageChoice::axial_kernel;
  s.voidage_sigma_m = 0.0;
  ASSERT_EQ(s.elastic_force, ElasticForceChoice::off);  // lfb's default (docs/validation.md)
  auto forces = [&](ElasticForceChoice choice) {
    LiquidSettings t = s;
    t.elastic_force = choice;
    LiquidModel model(t, column, kD, kRhoP, kG, 1);
    Particles p = stratified;
    model.update_interval(p, 0, 1e-5);
    model.add_forces(p);
    return p.fz;
  };
  const auto with = forces(ElasticForceChoice::foscolo_gibilaro);
  const auto without = forces(ElasticForceChoice::off);
  const double area = std::numbers::pi * 0.02 * 0.02, h = 0.012;
  const double expected = -3.2 * kG * kD * (kRhoP - kRhoL) * kVp * kVp / (area * h * h);
  for (std::size_t i = 0; i < with.size(); ++i) {
    const bool interior = stratified.z[i] > h && stratified.z[i] < 3 * h;
    EXPECT_NEAR(with[i] - without[i], interior ? expected : 0.0, 1e-9 * std::abs(expected));
  }
}

}  // namespace lfb
