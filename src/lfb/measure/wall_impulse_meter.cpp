#include "lfb/measure/wall_impulse_meter.hpp"

#include <algorithm>
#include <cmath>

namespace lfb {

WallImpulseMeter::WallImpulseMeter(const WallImpulseMeterSettings& s)
    : s_(s),
      bins_(std::max<std::size_t>(
          1, static_cast<std::size_t>(std::ceil(s.column_height_m / s.bin_height_m - 1e-9)))) {}

WallImpulseMeter::Tally& WallImpulseMeter::tally_at(std::size_t sample, std::size_t bin) {
  if (tallies_.size() < (sample + 1) * bins_) tallies_.resize((sample + 1) * bins_);
  return tallies_[sample * bins_ + bin];
}

std::size_t WallImpulseMeter::bin_of(double z) const {
  return std::min(bins_ - 1, static_cast<std::size_t>(std::max(0.0, z / s_.bin_height_m)));
}

void WallImpulseMeter::observe(const Particles& p, const WallLoads& loads, double time_s,
                               double dt_s, std::span<const std::uint32_t> new_to_old) {
  const std::size_t n = p.size();
  if (contacts_.size() != n) contacts_.assign(n, Contact{});
  if (!new_to_old.empty()) apply_permutation(contacts_, new_to_old);
  // The step just taken spans [t − dt, t]: its impulse belongs to the interval of its middle.
  const auto sample =
      static_cast<std::uint32_t>(std::max(0.0, (time_s - 0.5 * dt_s) / s_.sample_interval_s));
  for (std::size_t i = 0; i < n; ++i) {
    Contact& c = contacts_[i];
    const bool touching = loads.side_overlap_m[i] > 0.0;
    if (touching) {
      if (!c.active) {
        // First overlap: the step's second half kick has already taken dt/2 F_n / m off the
        // wall-normal velocity; add it back for the impact speed.
        const double r = std::hypot(p.x[i], p.y[i]);
        const double v_n = r > 0.0 ? (p.x[i] * p.vx[i] + p.y[i] * p.vy[i]) / r : 0.0;
        c = Contact{};
        c.active = true;
        c.start_s = time_s;
        c.height_m = p.z[i];
        c.impact_speed = std::max(v_n + 0.5 * dt_s * loads.side_n[i] * p.inv_mass[i], 0.0);
        // The collision is counted where and when it began.
        Tally& t = tally_at(sample, bin_of(c.height_m));
        t.collisions += 1.0;
        if (c.impact_speed > s_.speed_cutoff_m_s) t.fast_collisions += 1.0;
        t.impact_speed_sum += c.impact_speed;
      }
      const double impulse = loads.side_n[i] * dt_s;
      c.impulse += impulse;
      ++c.steps;
      const auto bin = static_cast<std::uint32_t>(bin_of(p.z[i]));
      if (c.enduring) {
        tally_at(sample, bin).impulse_enduring += impulse;
      } else {
        Pending* last = c.pending > 0 ? &c.parts[c.pending - 1] : nullptr;
        const bool same_part = last != nullptr && last->sample == sample && last->bin == bin;
        if (!same_part && c.pending < kPending)
          c.parts[c.pending++] = Pending{sample, bin, impulse};
        else  // the same interval and slab, or more of them than a collision spans: the last
          last->impulse += impulse;
        if (static_cast<double>(c.steps) * dt_s > s_.collisional_max_duration_s) {
          c.enduring = true;
          settle(c, true);
        }
      }
    } else if (c.active) {
      finish(c, p.id[i], dt_s);
    }
  }
}

void WallImpulseMeter::settle(Contact& c, bool enduring) {
  for (std::uint32_t k = 0; k < c.pending; ++k) {
    Tally& t = tally_at(c.parts[k].sample, c.parts[k].bin);
    (enduring ? t.impulse_enduring : t.impulse_collisional) += c.parts[k].impulse;
  }
  c.pending = 0;
}

void WallImpulseMeter::finish(Contact& c, std::int64_t id, double dt_s) {
  settle(c, c.enduring);
  ++total_;
  if (listener_)
    listener_(WallCollision{id, c.start_s, c.height_m, c.impact_speed, c.impulse,
                            static_cast<double>(c.steps) * dt_s});
  c.active = false;
}

WallImpulseMeter WallImpulseMeter::settled() const {
  WallImpulseMeter m = *this;
  m.listener_ = nullptr;
  for (Contact& c : m.contacts_)
    if (c.active) m.settle(c, c.enduring);
  return m;
}

}  // namespace lfb
