#pragma once
// Particle state files: CSV with a header, SI units, one row per particle.
//   id,x,y,z,vx,vy,vz[,diameter]
// Written sorted by id; read in any order. Extra columns are ignored on reading.

#include <filesystem>
#include <string>

#include "lfb/core/particles.hpp"
#include "lfb/io/atomic_file.hpp"

namespace lfb {

/// The particles as CSV text (id, x, y, z, vx, vy, vz, diameter), sorted by id, 17 digits.
std::string particles_csv(const Particles& p);
/// The same text in pieces of about 1 MB, for write_file_atomically.
void write_particles_csv(const Particles& p, const PieceSink& put);

/// Reads a particle CSV. Diameter comes from the file's `diameter` column when it has one, else
/// from `default_diameter_m`. Throws InputError naming the file, line and column on bad rows.
Particles read_particles_csv(const std::filesystem::path& path, double default_diameter_m,
                             double density_kg_m3);

}  // namespace lfb
