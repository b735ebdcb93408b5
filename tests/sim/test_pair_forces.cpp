// A law without memory takes each pair once (half lists) and gives its force to both particles.
// The sum must be Newton's: every particle gets the force of every overlapping partner, as a
// brute-force loop over all pairs computes it, on any number of threads and with the same bits.

#include <gtest/gtest.h>

#include <omp.h>
#include <algorithm>
#include <cmath>

#include "lfb/contact/contact_forces.hpp"
#include "lfb/contact/linear_spring_dashpot.hpp"
#include "lfb/core/random.hpp"
#include "lfb/sim/simulation.hpp"
#include "support/cases.hpp"

namespace lfb {

namespace {
// A crowded slab of spheres in the middle of a wide column (no wall within reach), at random
// positions and velocities: a few thousand overlaps, some deep, and every pair approaching or
// parting. Wide and flat so that the store is cut into many scatter blocks.
Particles crowded_slab(double d_min, double d_max, std::uint64_t seed) {
  Particles p;
  CounterRng rng(seed, RandomPurpose::test, 0, 0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  for (std::int64_t id = 0; id < 3000; ++id) {
    const Vec3 x{uniform(-0.12, 0.12), uniform(-0.03, 0.03), uniform(0.05, 0.07)};
    const Vec3 v{uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(-0.5, 0.5)};
    p.add(id, x, v, uniform(d_min, d_max), 2500.0);
  }
  return p;
}

Case slab_case() {
  Case c = testing::paper_dry_case();
  c.column = {0.4, 0.12};
  c.gravity.acceleration_m_s2 = 9.81;
  return c;
}

// The case's linear law for a coefficient of restitution e (particles or walls).
LinearSpringDashpot linear_law(const Case& c, double e) {
  return LinearSpringDashpot::from_restitution(c.contact.stiffness_n_m, e, c.contact.repulsive_only,
                                               c.contact.calibration);
}

// m g + Σ_{j ≠ i} F_ij over all pairs, for particle slot i of `p`.
Vec3 brute_force(const Particles& p, const Case& c, std::size_t i) {
  const LinearSpringDashpot law = linear_law(c, c.contact.restitution);
  Vec3 f{0.0, 0.0, -p.mass[i] * c.gravity.acceleration_m_s2};
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j == i) continue;
    const Vec3 d{p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]};
    const double dist = std::sqrt(dot(d, d)), reach = p.radius[i] + p.radius[j];
    if (dist >= reach) continue;
    const Vec3 n = (1.0 / dist) * d;
    const double approach = dot(p.velocity(i) - p.velocity(j), n);
    const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
    f -= law.force(reach - dist, approach, m_eff, p.radius[i] * p.radius[j] / reach) * n;
  }
  return f;
}
}  // namespace

TEST(PairForces, EachPairTakenOnceGivesBothParticlesTheBruteForceSum) {
  for (const double d_max : {0.008, 0.011}) {  // equal spheres, and sizes 8 to 11 mm
    const Case c = slab_case();
    const Particles start = crowded_slab(0.008, d_max, 17);
    Particles first;
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      const Simulation sim(c, start);
      ASSERT_TRUE(sim.neighbor_list().half());
      const Particles& p = sim.particles();
      // At least four scatter blocks, so that three threads meet at two seams.
      ASSERT_GE(p.size() / (sim.neighbor_list().reach() + 1), 4u);
      if (threads == 1) {
        double largest = 0.0, worst = 0.0;
        std::size_t overlapping = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          const Vec3 expected = brute_force(p, c, i);
          const Vec3 got{p.fx[i], p.fy[i], p.fz[i]};
          largest = std::max(largest, std::sqrt(dot(expected, expected)));
          worst = std::max(worst, std::sqrt(dot(got - expected, got - expected)));
          overlapping +=
              std::abs(expected.z + p.mass[i] * c.gravity.acceleration_m_s2) > 0.0 ? 1 : 0;
        }
        EXPECT_GT(overlapping, p.size() / 2) << "most particles must touch another";
        EXPECT_LT(worst, 1e-12 * largest) << "largest force " << largest << " N";
        first = p;
      } else {
        EXPECT_EQ(p.id, first.id) << threads << " threads";
        EXPECT_EQ(p.fx, first.fx) << threads << " threads";
        EXPECT_EQ(p.fy, first.fy) << threads << " threads";
        EXPECT_EQ(p.fz, first.fz) << threads << " threads";
      }
    }
  }
  omp_set_num_threads(1);
}

// With half lists the step drifts each block inside the force loop, just before the loop reads
// it, with the lists of the last build; where the drift made them stale, they are built again and
// the forces computed again. After every step the forces must be those of the new positions and
// half-step velocities: the brute-force sum's, and bit for bit those that one evaluation with the
// lists the step leaves gives (which the speculative pass alone does not, after a rebuild).
TEST(PairForces, DriftInsideTheLoopGivesTheForcesOfTheNewPositions) {
  const Case c = slab_case();
  const ContactModel<LinearSpringDashpot, NoFriction> model{
      linear_law(c, c.contact.restitution), linear_law(c, c.contact.wall_restitution), {}, {}};
  const Vec3 gravity{0.0, 0.0, -c.gravity.acceleration_m_s2};
  omp_set_num_threads(2);  // two runs of blocks: the first blocks are readied before either runs
  Simulation sim(c, crowded_slab(0.008, 0.008, 23));
  std::size_t rebuild_steps = 0, checked = 0;
  for (int step = 1; step <= 400 && rebuild_steps < 4; ++step) {
    const std::uint64_t builds = sim.neighbor_list().builds();
    sim.step();
    const bool rebuilt = sim.neighbor_list().builds() != builds;
    rebuild_steps += rebuilt ? 1 : 0;
    if (!rebuilt && step % 50 != 1) continue;
    SCOPED_TRACE(::testing::Message() << "step " << step << (rebuilt ? " (rebuilt)" : ""));
    const Particles& p = sim.particles_as_stepped();
    double largest = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 expected = brute_force(p, c, i);
      const Vec3 got{p.fx[i], p.fy[i], p.fz[i]};
      largest = std::max(largest, std::sqrt(dot(expected, expected)));
      worst = std::max(worst, std::sqrt(dot(got - expected, got - expected)));
    }
    EXPECT_LT(worst, 1e-12 * largest);
    Particles again = p;
    WallLoads loads;
    loads.resize(again.size());
    ContactHistory history;
    NextBlockForces scratch;
    compute_contact_forces(again, sim.neighbor_list(), c.column, model, gravity, c.time.time_step_s,
                           loads, history, scratch, again.equal_spheres());
    EXPECT_EQ(again.fx, p.fx);
    EXPECT_EQ(again.fy, p.fy);
    EXPECT_EQ(again.fz, p.fz);
    ++checked;
  }
  EXPECT_GE(rebuild_steps, 2u) << "the lists must go stale during the test";
  EXPECT_GE(checked, 4u);
  omp_set_num_threads(1);
}

}  // namespace lfb
