#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "lfb/contact/neighbor_list.hpp"
#include "lfb/core/random.hpp"
#include "lfb/geometry/insertion.hpp"

namespace lfb {

namespace {
using PairSet = std::set<std::pair<std::int64_t, std::int64_t>>;

// Every ordered pair (id_i, id_j), i ≠ j, closer than r_i + r_j + skin, by looking at all pairs.
PairSet brute_force(const Particles& p, double skin) {
  PairSet s;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (i == j) continue;
      const double cut = p.radius[i] + p.radius[j] + skin;
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      if (dx * dx + dy * dy + dz * dz < cut * cut) s.insert({p.id[i], p.id[j]});
    }
  return s;
}

PairSet listed(const Particles& p, const NeighborList& nl) {
  PairSet s;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j : nl.of(i))
      EXPECT_TRUE(s.insert({p.id[i], p.id[j]}).second) << "duplicate";
  return s;
}

// A hexagonal close packing of spacing 0.98 d (every neighbour overlaps a little), clipped to
// the column with centres up to 0.3 r beyond the walls: a packed bed pressed into every wall.
Particles packed_bed(const Column& c, double d) {
  Particles p;
  const double a = 0.98 * d, r = 0.5 * d;
  const double dz = a * std::sqrt(2.0 / 3.0);
  std::int64_t id = 0;
  for (int layer = 0; (layer * dz) + 0.7 * r <= c.height_m; ++layer) {
    const double z = 0.7 * r + layer * dz;
    const double ox = (layer % 3) * 0.5 * a, oy = (layer % 3) * a / (2.0 * std::sqrt(3.0));
    for (int row = -20; row <= 20; ++row)
      for (int col = -20; col <= 20; ++col) {
        const double x = ox + col * a + (row % 2 ? 0.5 * a : 0.0),
                     y = oy + row * a * std::sqrt(3.0) / 2.0;
        if (std::hypot(x, y) <= c.radius_m() - 0.7 * r) p.add(id++, {x, y, z}, {}, d, 2500.0);
      }
  }
  return p;
}
}  // namespace

TEST(NeighborList, FindsExactlyTheBruteForcePairsInARandomGas) {
  const Column column{0.04, 0.48};
  Particles p = insert_random(column, {201, 0.008, 2500.0, 11});
  NeighborList nl(column, 0.0008, 0.008);
  std::vector<std::uint32_t> perm;
  nl.build(p, perm);
  EXPECT_EQ(listed(p, nl), brute_force(p, 0.0008));
}

TEST(NeighborList, FindsExactlyTheBruteForcePairsInAPackedBedAgainstTheWalls) {
  const Column column{0.04, 0.06};
  Particles p = packed_bed(column, 0.008);
  ASSERT_GT(p.size(), 100u);
  NeighborList nl(column, 0.0008, 0.008);
  std::vector<std::uint32_t> perm;
  nl.build(p, perm);
  const PairSet expected = brute_force(p, 0.0008);
  EXPECT_GT(expected.size(), 8 * p.size());  // dense: about 12 neighbours each
  EXPECT_EQ(listed(p, nl), expected);
}

TEST(NeighborList, FindsExactlyTheBruteForcePairsForMixedSizesInAWideColumn) {
  const Column column{0.3, 0.05};
  Particles p = insert_random(column, {3000, 0.004, 2500.0, 5});
  // Shrink some particles so the cutoff differs pair by pair.
  for (std::size_t i = 0; i < p.size(); i += 3)
    p.radius[i] *= 0.5;
  NeighborList nl(column, 0.001, 0.004);
  std::vector<std::uint32_t> perm;
  nl.build(p, perm);
  EXPECT_EQ(listed(p, nl), brute_force(p, 0.001));
}

// The Verlet guarantee: until a particle has moved half the skin, every pair in contact is listed.
TEST(NeighborList, StaysCompleteUntilHalfTheSkinIsUsed) {
  const Column column{0.04, 0.06};
  Particles p = packed_bed(column, 0.008);
  const double skin = 0.0008;
  NeighborList nl(column, skin, 0.008);
  std::vector<std::uint32_t> perm;
  nl.build(p, perm);
  CounterRng rng(3, RandomPurpose::test, 0, 0);
  double max_d2 = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Random directions, lengths up to just under skin/2.
    double dx = rng.normal(), dy = rng.normal(), dz = rng.normal();
    const double s = 0.4999 * skin * rng.uniform() / std::sqrt(dx * dx + dy * dy + dz * dz);
    p.x[i] += s * dx, p.y[i] += s * dy, p.z[i] += s * dz;
    max_d2 = std::max(max_d2, s * s * (dx * dx + dy * dy + dz * dz));
  }
  ASSERT_FALSE(nl.is_stale(max_d2));
  const PairSet in_list = listed(p, nl);
  for (const auto& pair : brute_force(p, 0.0))
    EXPECT_TRUE(in_list.count(pair)) << "missed a contact";
  EXPECT_TRUE(nl.is_stale(0.2501 * skin * skin));
}

TEST(NeighborList, BuildSortsParticlesByCellAndReportsThePermutation) {
  const Column column{0.04, 0.48};
  Particles p = insert_random(column, {201, 0.008, 2500.0, 2});
  const Particles before = p;
  NeighborList nl(column, 0.0008, 0.008);
  std::vector<std::uint32_t> perm;
  nl.build(p, perm);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p.id[k], before.id[perm[k]]);
    EXPECT_EQ(p.z[k], before.z[perm[k]]);
  }
  // Sorted by cell, z slowest: the heights rise from one cell layer to the next.
  for (std::size_t k = 1; k < p.size(); ++k)
    EXPECT_GE(p.z[k], p.z[k - 1] - 0.009) << k;
  // A second build of the same positions changes nothing.
  nl.build(p, perm);
  for (std::size_t k = 0; k < p.size(); ++k)
    EXPECT_EQ(perm[k], k);
}

// A bed wider than it is tall is sorted across its width (x slowest), so that a particle's
// partners lie within three thin x-slabs of the store, not within three whole z-layers.
TEST(NeighborList, SortsAWideShallowBedInSlabsAcrossItsWidth) {
  const Column column{0.3, 0.05};
  Particles p = insert_random(column, {3000, 0.004, 2500.0, 7});
  NeighborList nl(column, 0.001, 0.004);
  std::vector<std::uint32_t> perm;
  nl.build(p, perm);
  const double slab = 0.3 / std::floor(0.3 / 0.005);  // cells at least d + skin wide
  for (std::size_t k = 1; k < p.size(); ++k)
    ASSERT_GE(p.x[k], p.x[k - 1] - slab) << k;
  // Within a slab the store runs through the z-columns of cells, y then z.
  std::size_t partners_far = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j : nl.of(i))
      partners_far += std::abs(static_cast<double>(j) - static_cast<double>(i)) > 400.0;
  EXPECT_EQ(partners_far, 0u) << "3000 particles in 60 slabs: a partner is at most 2 slabs away";
}

}  // namespace lfb
