#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lfb/core/error.hpp"
#include "lfb/io/atomic_file.hpp"
#include "lfb/io/particle_file.hpp"

namespace lfb {

namespace {
std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "lfb_test_particle_file";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  write_file_atomically(path, text);
  return path;
}
}  // namespace

TEST(ParticleFile, WritesSortedByIdAndReadsBackEveryBit) {
  Particles p;
  p.add(7, {0.1, 0.2, 1.0 / 3.0}, {-1e-9, 2.5, 0.0}, 0.008, 2500);
  p.add(3, {-0.01, 0.0, 0.3}, {0, 0, -0.1}, 0.004, 2500);
  const std::string text = particles_csv(p);
  EXPECT_EQ(text.substr(0, text.find('\n')), "id,x,y,z,vx,vy,vz,diameter");
  EXPECT_EQ(text.find("\n3,"), text.find('\n'));  // id 3 first
  const Particles q = read_particles_csv(temp_file("roundtrip.csv", text), 0.001, 2500);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.id[1], 7);
  EXPECT_EQ(q.z[1], 1.0 / 3.0);
  EXPECT_EQ(q.vx[1], -1e-9);
  EXPECT_EQ(q.radius[0], 0.002);
}

TEST(ParticleFile, DiameterColumnIsOptional) {
  const Particles q = read_particles_csv(
      temp_file("nodiam.csv", "id,x,y,z,vx,vy,vz\n1,0,0,0.1,0,0,0\n"), 0.008, 2500);
  EXPECT_DOUBLE_EQ(q.radius[0], 0.004);
}

TEST(ParticleFile, BadRowsNameTheLine) {
  try {
    read_particles_csv(
        temp_file("bad.csv", "id,x,y,z,vx,vy,vz\n1,0,0,0.1,0,0,0\n2,0,abc,0,0,0,0\n"), 0.008, 2500);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      read_particles_csv(temp_file("dup.csv", "id,x,y,z,vx,vy,vz\n1,0,0,0,0,0,0\n1,0,0,0,0,0,0\n"),
                         0.008, 2500),
      InputError);
  EXPECT_THROW(read_particles_csv(temp_file("hdr.csv", "id,x,y\n1,0,0\n"), 0.008, 2500),
               InputError);
}

// Found by fuzz_particle_file: an id of 1e308 was cast to an integer (undefined behaviour), and
// nan or inf passed for positions and velocities. Each is refused with the line and the column.
TEST(ParticleFile, NumbersMustBeFiniteAndIdsIntegersOfAtMost2To53) {
  auto refusal = [](const std::string& name, const std::string& row) {
    try {
      read_particles_csv(temp_file(name, "id,x,y,z,vx,vy,vz\n" + row + "\n"), 0.008, 2500);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("big_id.csv", "1e308,0,0,0.1,0,0,0").find("id must be an integer"),
            std::string::npos);
  EXPECT_NE(refusal("half_id.csv", "1.5,0,0,0.1,0,0,0").find("id must be an integer"),
            std::string::npos);
  EXPECT_NE(refusal("nan_x.csv", "1,nan,0,0.1,0,0,0").find("'nan' in column 'x' is not finite"),
            std::string::npos);
  EXPECT_NE(refusal("inf_vz.csv", "1,0,0,0.1,0,0,-inf").find("column 'vz' is not finite"),
            std::string::npos);
  EXPECT_EQ(refusal("max_id.csv", "9007199254740992,0,0,0.1,0,0,0"), "accepted");
}

}  // namespace lfb
