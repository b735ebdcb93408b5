#include "lfb/core/particles.hpp"

#include <algorithm>
#include <array>
#include <numbers>
#include <numeric>

namespace lfb {

void Particles::add(std::int64_t particle_id, Vec3 position, Vec3 velocity, double diameter_m,
                    double density_kg_m3) {
  const double r = 0.5 * diameter_m;
  const double m = density_kg_m3 * std::numbers::pi / 6.0 * diameter_m * diameter_m * diameter_m;
  id.push_back(particle_id);
  x.push_back(position.x);
  y.push_back(position.y);
  z.push_back(position.z);
  vx.push_back(velocity.x);
  vy.push_back(velocity.y);
  vz.push_back(velocity.z);
  for (auto* a : {&fx, &fy, &fz, &wx, &wy, &wz, &tx, &ty, &tz})
    a->push_back(0.0);
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
}

namespace {
// Every per-particle array of doubles, in the order checkpoints store them (P: const or not).
template <class P>
auto all_double_arrays(P& p) {
  return std::array{&p.x,  &p.y,      &p.z,    &p.vx,       &p.vy,         &p.vz, &p.fx,
                    &p.fy, &p.fz,     &p.wx,   &p.wy,       &p.wz,         &p.tx, &p.ty,
                    &p.tz, &p.radius, &p.mass, &p.inv_mass, &p.inv_inertia};
}
}  // namespace

std::vector<std::vector<double>*> Particles::double_arrays() {
  const auto all = all_double_arrays(*this);
  return {all.begin(), all.end()};
}

void Particles::reorder(std::span<const std::uint32_t> new_to_old) {
  apply_permutation(id, new_to_old);
  for (auto* a : double_arrays())
    apply_permutation(*a, new_to_old);
}

void Particles::save(ArchiveWriter& out) const {
  out.put(id);
  for (const auto* a : all_double_arrays(*this))
    out.put(*a);
}

void Particles::load(ArchiveReader& in) {
  in.get(id);
  for (auto* a : double_arrays()) {
    in.get(*a);
    if (a->size() != id.size()) in.fail("particle arrays of different lengths");
  }
}

std::vector<std::uint32_t> Particles::order_by_id() const {
  std::vector<std::uint32_t> order(size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return id[a] < id[b]; });
  return order;
}

bool Particles::equal_spheres() const {
  for (std::size_t i = 1; i < size(); ++i)
    if (mass[i] != mass[0] || radius[i] != radius[0]) return false;
  return true;
}

double Particles::max_diameter() const {
  double r = 0.0;
  for (double ri : radius)
    r = std::max(r, ri);
  return 2.0 * r;
}

}  // namespace lfb
