#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "lfb/sim/run_length.hpp"

namespace lfb {

// Without time.max_duration_s the run stops at its duration, wherever it starts from.
TEST(RunLength, WithoutAMaximumTheRunStopsAtItsDuration) {
  const RunLength length(30.0, 0.0, 0.01);
  EXPECT_FALSE(length.extensible());
  EXPECT_EQ(length.duration_steps(), 3000u);
  EXPECT_EQ(length.max_steps(), 3000u);
  for (std::uint64_t step : {0u, 1u, 2999u, 3000u})
    EXPECT_EQ(length.check_at_or_after(step), 3000u) << step;
  EXPECT_FALSE(RunLength(30.0, 30.0, 0.01).extensible());  // a maximum equal to the duration
}

// The paper's sweep: 30 s, checked every 7.5 s after, up to 45 s.
TEST(RunLength, ChecksEveryQuarterOfTheDurationUpToTheMaximum) {
  const RunLength length(30.0, 45.0, 0.01);
  EXPECT_TRUE(length.extensible());
  EXPECT_EQ(length.extension_steps(), 750u);
  std::vector<std::uint64_t> checks;
  for (std::uint64_t at = length.check_at_or_after(0);; at = length.check_at_or_after(at + 1)) {
    checks.push_back(at);
    if (at >= length.max_steps()) break;
  }
  EXPECT_EQ(checks, (std::vector<std::uint64_t>{3000, 3750, 4500}));
  // A maximum off the grid of quarters is the last check itself.
  const RunLength odd(30.0, 40.0, 0.01);
  EXPECT_EQ(odd.check_at_or_after(3751), 4000u);
  EXPECT_EQ(odd.check_at_or_after(4000), 4000u);
}

// A run resumed from a checkpoint at any step goes on to the check the uninterrupted run would
// make next: the check points are a property of the case, not of where the run was resumed.
TEST(RunLength, AResumedRunStopsWhereTheUninterruptedOneStops) {
  const RunLength length(1.0, 2.3, 1e-3);  // checks at 1000, 1250, 1500, 1750, 2000, 2250, 2300
  const std::vector<std::uint64_t> checks{1000, 1250, 1500, 1750, 2000, 2250, 2300};
  for (std::uint64_t step = 0; step <= 2300; ++step) {
    std::uint64_t expected = 0;
    for (std::uint64_t c : checks)
      if (c >= step) {
        expected = c;
        break;
      }
    ASSERT_EQ(length.check_at_or_after(step), expected) << "resumed at step " << step;
  }
}

// Durations too short for quarters still advance by at least one step.
TEST(RunLength, AShortRunAdvancesByAtLeastOneStep) {
  const RunLength length(1e-5, 1e-4, 1e-5);
  EXPECT_EQ(length.extension_steps(), 1u);
  EXPECT_EQ(length.check_at_or_after(2), 2u);
  EXPECT_EQ(length.check_at_or_after(11), 10u);  // past the end: the end
}

}  // namespace lfb
