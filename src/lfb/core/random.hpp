#pragma once
// Counter-based random numbers: Philox4x32-10 (Salmon, Moraes, Dror, Shaw, SC'11).
// A draw is a pure function of (seed, purpose, particle id, index), so a run gives the same
// numbers on any thread count and after a restart, and a checkpoint needs no generator state.

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace lfb {

/// What a stream of random numbers is used for; separates streams that share the other keys.
enum class RandomPurpose : std::uint32_t {
  insertion = 1,
  initial_velocity = 2,
  fluid_fluctuation = 3,
  test = 99,
};

class CounterRng {
 public:
  CounterRng(std::uint64_t seed, RandomPurpose purpose, std::uint64_t particle_id,
             std::uint64_t index)
      : key_{static_cast<std::uint32_t>(seed),
             static_cast<std::uint32_t>(seed >> 32) ^
                 (static_cast<std::uint32_t>(purpose) * 0x9E3779B9u)},
        counter_{0u, static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(index >> 32),
                 static_cast<std::uint32_t>(particle_id)} {
    // The high half of the particle id goes into the key so ids above 2^32 stay distinct.
    key_[0] ^= static_cast<std::uint32_t>(particle_id >> 32) * 0xBB67AE85u;
  }

  /// Uniform on the open interval (0, 1), 53 random bits.
  double uniform() {
    const std::uint64_t bits = next_u64() >> 11;
    return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
  }

  /// Standard normal deviate: the ziggurat of Marsaglia & Tsang (J. Stat. Softw. 5(8), 2000),
  /// 128 layers, one 32-bit draw for 97.2% of the deviates (four per Philox block).
  double normal() {
    const auto hz = static_cast<std::int32_t>(next_u32());
    const std::uint32_t iz = static_cast<std::uint32_t>(hz) & 127u;
    const ZigguratTables& t = ziggurat_tables();
    if (static_cast<std::uint32_t>(hz < 0 ? -static_cast<std::int64_t>(hz) : hz) < t.k[iz])
      return hz * t.w[iz];
    return normal_tail(hz, iz);
  }

  /// Standard normal deviate by Box-Muller (the reference the ziggurat is tested against).
  double normal_box_muller() {
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    return r * std::cos(2.0 * std::numbers::pi * uniform());
  }

  std::uint32_t next_u32() {
    if (used_ >= 4) refill();
    return block_[used_++];
  }

  std::uint64_t next_u64() {
    const std::uint64_t hi = next_u32();
    return (hi << 32) | next_u32();
  }

  /// The raw Philox4x32-10 bijection, exposed for its known-answer test.
  static std::array<std::uint32_t, 4> philox(std::array<std::uint32_t, 4> ctr,
                                             std::array<std::uint32_t, 2> key) {
    constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
    constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
    for (int round = 0; round < 10; ++round) {
      const std::uint64_t p0 = static_cast<std::uint64_t>(kM0) * ctr[0];
      const std::uint64_t p1 = static_cast<std::uint64_t>(kM1) * ctr[2];
      ctr = {static_cast<std::uint32_t>(p1 >> 32) ^ ctr[1] ^ key[0], static_cast<std::uint32_t>(p1),
             static_cast<std::uint32_t>(p0 >> 32) ^ ctr[3] ^ key[1],
             static_cast<std::uint32_t>(p0)};
      key[0] += kW0;
      key[1] += kW1;
    }
    return ctr;
  }

 private:
  struct ZigguratTables {
    std::uint32_t k[128];
    double w[128], f[128];
  };
  static const ZigguratTables& ziggurat_tables();
  double normal_tail(std::int32_t hz, std::uint32_t iz);

  void refill() {
    block_ = philox(counter_, key_);
    ++counter_[0];
    used_ = 0;
  }

  std::array<std::uint32_t, 2> key_;
  std::array<std::uint32_t, 4> counter_;
  std::array<std::uint32_t, 4> block_{};
  int used_ = 4;
};

}  // namespace lfb
