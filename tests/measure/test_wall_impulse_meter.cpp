// The wall-impulse tallies on synthetic steps: the impulse lands in the interval and slab where
// it acts, a contact is counted once where it began, and a contact still open at the end counts
// with its impulse so far (settled()).

#include <gtest/gtest.h>

#include "lfb/contact/wall_loads.hpp"
#include "lfb/core/particles.hpp"
#include "lfb/measure/wall_impulse_meter.hpp"

namespace lfb {

namespace {
struct Pressed {
  Particles p;
  WallLoads loads;
  Pressed() {
    p.add(0, {0.016, 0, 0.03}, {0.01, 0, 0}, 0.008, 2500);
    loads.resize(1);
  }
  void touch(double force) {
    loads.side_overlap_m[0] = force > 0.0 ? 1e-6 : 0.0;
    loads.side_n[0] = force;
    loads.touched[0] = force > 0.0 ? 1 : 0;
  }
};
}  // namespace

TEST(WallImpulseMeterMeasure, ImpulseLandsWhereItActsAndOpenContactsAreSettled) {
  WallImpulseMeterSettings s;
  s.bin_height_m = 0.012;
  s.column_height_m = 0.048;
  s.sample_interval_s = 0.01;
  s.collisional_max_duration_s = 0.016;
  WallImpulseMeter meter(s);
  Pressed b;
  const double dt = 1e-3, f = 0.002;
  // Pressed on the wall from t = 5 ms to the end (35 ms): 31 steps of f dt, an enduring contact.
  for (int k = 1; k <= 35; ++k) {
    b.touch(k >= 5 ? f : 0.0);
    meter.observe(b.p, b.loads, k * dt, dt, {});
  }
  // Nothing has ended yet: the tallies hold only what became enduring (after 16 ms).
  double enduring = 0.0, collisional = 0.0, collisions = 0.0;
  const WallImpulseMeter settled = meter.settled();
  std::vector<double> per_interval(settled.samples(), 0.0);
  for (std::size_t j = 0; j < settled.samples(); ++j)
    for (std::size_t k = 0; k < settled.bins(); ++k) {
      enduring += settled.tally(j, k).impulse_enduring;
      collisional += settled.tally(j, k).impulse_collisional;
      collisions += settled.tally(j, k).collisions;
      per_interval[j] += settled.tally(j, k).impulse_enduring;
    }
  EXPECT_NEAR(enduring, 31 * f * dt, 1e-15);
  EXPECT_EQ(collisional, 0.0);
  EXPECT_EQ(collisions, 1.0);
  // A step belongs to the interval of its middle: steps 5-10 (spanning 4-10 ms) fall in
  // [0, 10 ms), 11-20 in the next, 31-35 in the last; the slab of z = 0.03 m is the third.
  ASSERT_EQ(per_interval.size(), 4u);
  EXPECT_NEAR(per_interval[0], 6 * f * dt, 1e-15);
  EXPECT_NEAR(per_interval[1], 10 * f * dt, 1e-15);
  EXPECT_NEAR(per_interval[3], 5 * f * dt, 1e-15);
  EXPECT_NEAR(settled.tally(2, 2).impulse_enduring, 10 * f * dt, 1e-15);
  EXPECT_EQ(meter.collisions_total(), 0u);  // no contact has ended
  // A short contact afterwards is collisional, counted where it began.
  b.touch(0.0);
  meter.observe(b.p, b.loads, 0.036, dt, {});
  for (int k = 37; k <= 40; ++k) {
    b.touch(f);
    meter.observe(b.p, b.loads, k * dt, dt, {});
  }
  b.touch(0.0);
  meter.observe(b.p, b.loads, 0.041, dt, {});
  EXPECT_NEAR(meter.tally(3, 2).impulse_collisional, 4 * f * dt, 1e-15);
  EXPECT_EQ(meter.collisions_total(), 2u);
}

}  // namespace lfb
