#include "lfb/sim/bed_outlook.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "lfb/fluid/force_balance.hpp"
#include "lfb/fluid/liquid_model.hpp"

namespace lfb {

BedOutlook bed_outlook(const Case& c, std::size_t count) {
  const auto& l = c.liquid;
  const double d = c.particles.diameter_m;
  const LiquidModel liquid(l, c.column, d, c.particles.density_kg_m3, c.gravity.acceleration_m_s2,
                           c.seed);
  const SphereInLiquid sphere{d, c.particles.density_kg_m3, l.density_kg_m3, l.viscosity_pa_s,
                              c.gravity.acceleration_m_s2};
  BedOutlook o;
  o.solid_fraction =
      homogeneous_bed_solid_fraction(l, d, c.particles.density_kg_m3, c.gravity.acceleration_m_s2);
  const double volume = std::numbers::pi / 6.0 * d * d * d;
  o.bed_height_m =
      static_cast<double>(count) * volume / (c.column.cross_section_m2() * o.solid_fraction);
  o.carried_to_lid = l.superficial_velocity_m_s >= liquid.constants().terminal_velocity_m_s;
  o.taller_than_column = !o.carried_to_lid && o.bed_height_m > c.column.height_m;
  if (!o.reaches_lid()) return o;
  const double net_up_n = liquid.drag_on_resting_particle(1.0 - 0.6).z - sphere.buoyant_weight_n();
  if (net_up_n <= 0.0) return o;
  o.lid_load_n = static_cast<double>(count) * net_up_n;
  // The top layer covers about 0.7 of the cross-section.
  o.lid_layer_particles =
      std::max(1.0, 0.7 * c.column.cross_section_m2() / (0.25 * std::numbers::pi * d * d));
  if (c.contact.law == NormalLaw::linear_spring_dashpot) {
    const double per_particle_n = o.lid_load_n / o.lid_layer_particles;
    o.lid_overlap_diameters = per_particle_n / c.contact.stiffness_n_m / d;
    o.stiffness_for_a_tenth_n_m = per_particle_n / (0.1 * d);
  }
  return o;
}

std::string BedOutlook::lid_warning(const Case& c) const {
  if (carried_to_lid)
    return "u_sf is at or above the terminal velocity: the bed will be carried to the lid";
  if (!taller_than_column) return {};
  char text[160];
  std::snprintf(text, sizeof text,
                "the homogeneous bed (%.3g m) is taller than the column (%.3g m): the bed will "
                "reach the lid",
                bed_height_m, c.column.height_m);
  return text;
}

std::string BedOutlook::overlap_warning(const Case& c) const {
  if (!(lid_overlap_diameters > 0.5 * c.contact.max_overlap_fraction)) return {};
  char text[320];
  std::snprintf(text, sizeof text,
                "the particles pressed on the lid would overlap it by about %.2g of a diameter "
                "(contact.max_overlap_fraction = %.2g): the run is likely to stop there; "
                "contact.stiffness_n_m of %.3g N/m or more holds the load within a tenth of a "
                "diameter (check the time step against it)",
                lid_overlap_diameters, c.contact.max_overlap_fraction, stiffness_for_a_tenth_n_m);
  return text;
}

std::vector<std::string> BedOutlook::warnings(const Case& c) const {
  std::vector<std::string> all;
  for (std::string w : {lid_warning(c), overlap_warning(c)})
    if (!w.empty()) all.push_back(std::move(w));
  return all;
}

}  // namespace lfb
