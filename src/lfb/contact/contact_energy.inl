#pragma once
// Implementation of contact_energy (included by contact_forces.hpp).

#include "lfb/core/ordered_sum.hpp"

namespace lfb {

template <class Normal, class Tangential>
double contact_energy(const Particles& p, const NeighborList& nl, const Column& column,
                      const ContactModel<Normal, Tangential>& model,
                      const ContactHistory& history) {
  const double R = column.radius_m(), H = column.height_m;
  // A full list holds each pair twice: half of it from each particle's list.
  const double share = nl.half() ? 1.0 : 0.5;
  return ordered_sum(p.size(), [&](std::size_t i) {
    const double ri = p.radius[i];
    double u = 0.0;
    const auto list = nl.of(i);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::uint32_t j = list[k];
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
      const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double overlap = ri + p.radius[j] - dist;
      if (overlap <= 0.0) continue;
      const double r_eff = ri * p.radius[j] / (ri + p.radius[j]);
      u += share * model.particle.energy(overlap, r_eff);
      if constexpr (Tangential::enabled)
        u += share * model.tangential.energy(history.pair[nl.offsets()[i] + k],
                                             model.particle.stiffness(overlap, r_eff));
    }
    const double side = std::sqrt(p.x[i] * p.x[i] + p.y[i] * p.y[i]) - (R - ri);
    const double walls[3] = {side, ri - p.z[i], p.z[i] + ri - H};
    for (int w = 0; w < 3; ++w) {
      if (walls[w] <= 0.0) continue;
      u += model.wall.energy(walls[w], ri);
      if constexpr (Tangential::enabled) {
        const Vec3& s = w == 0 ? history.side[i] : (w == 1 ? history.bottom[i] : history.lid[i]);
        u += model.wall_tangential.energy(s, model.wall.stiffness(walls[w], ri));
      }
    }
    return u;
  });
}

}  // namespace lfb
