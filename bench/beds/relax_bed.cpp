// Relaxes a tiled bed (tile_bed.py) under the peer-bench case: the seams hold contacts that the
// settled bed never had, whose springs would turn into a burst of kinetic energy. Runs `cycles`
// times `steps` steps, each time starting again from rest, then writes the bed as a LAMMPS data
// file like the settled ones.
//
//   relax_bed in.data N out.data [cycles=30] [steps=60]

#include <cstdio>
#include <cstdlib>
#include <string>

#include "../lammps_data.hpp"
#include "../peer_case.hpp"
#include "lfb/sim/simulation.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: relax_bed in.data N out.data [cycles] [steps]\n");
    return 2;
  }
  const long n = std::atol(argv[2]);
  const int cycles = argc > 4 ? std::atoi(argv[4]) : 30;
  const int steps = argc > 5 ? std::atoi(argv[5]) : 60;
  const lfb::Case c = lfb::bench::peer_case(n);
  lfb::Particles p = lfb::bench::read_lammps_granular_data(argv[1]);
  for (int k = 0; k <= cycles; ++k) {
    lfb::Simulation sim(c, p);
    for (int s = 0; s < steps; ++s)
      sim.step();
    std::printf("cycle %d KE %.4e J after %d steps\n", k, sim.energies().kinetic_j(), steps);
    std::fflush(stdout);
    p = sim.particles();
    if (k == cycles) break;  // the last cycle keeps its velocities: a bed as it moves
    for (auto* v : {&p.vx, &p.vy, &p.vz})
      v->assign(v->size(), 0.0);
  }
  std::FILE* f = std::fopen(argv[3], "w");
  if (!f) return 1;
  const double R = 0.5 * c.column.diameter_m;
  double zmax = 0.0;
  for (double z : p.z)
    zmax = zmax > z ? zmax : z;
  std::fprintf(f, "LAMMPS data file: %ld spheres, relaxed by bench/beds/relax_bed\n\n", n);
  // 2 atom types, as LIGGGHTS writes its beds: its inputs make the walls material type 2.
  std::fprintf(f, "%zu atoms\n2 atom types\n\n%.16e %.16e xlo xhi\n%.16e %.16e ylo yhi\n", p.size(),
               -R, R, -R, R);
  std::fprintf(f, "%.16e %.16e zlo zhi\n\nAtoms\n\n", -0.002, zmax + 3.0 * 0.008);
  const auto order = p.order_by_id();
  for (auto i : order)
    std::fprintf(
        f, "%lld 1 %.16e %.16e %.16e %.16e %.16e 0 0 0\n", static_cast<long long>(p.id[i]),
        2.0 * p.radius[i],
        p.mass[i] / (std::numbers::pi / 6.0 * 8.0 * p.radius[i] * p.radius[i] * p.radius[i]),
        p.x[i], p.y[i], p.z[i]);
  std::fprintf(f, "\nVelocities\n\n");
  for (auto i : order)
    std::fprintf(f, "%lld %.16e %.16e %.16e 0 0 0\n", static_cast<long long>(p.id[i]), p.vx[i],
                 p.vy[i], p.vz[i]);
  return std::fclose(f) == 0 ? 0 : 1;
}
