#include "lfb/io/particle_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "lfb/core/error.hpp"

namespace lfb {

void write_particles_csv(const Particles& p, const PieceSink& put) {
  std::string out = "id,x,y,z,vx,vy,vz,diameter\n";
  constexpr std::size_t kPiece = 1 << 20;
  out.reserve(kPiece + 512);
  char buf[512];
  for (std::uint32_t i : p.order_by_id()) {
    const int n = std::snprintf(buf, sizeof buf, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                                static_cast<long long>(p.id[i]), p.x[i], p.y[i], p.z[i], p.vx[i],
                                p.vy[i], p.vz[i], 2.0 * p.radius[i]);
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() >= kPiece) {
      put(out);
      out.clear();
    }
  }
  put(out);
}

std::string particles_csv(const Particles& p) {
  std::string all;
  write_particles_csv(p, [&](std::string_view piece) { all += piece; });
  return all;
}

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' '))
      cell.pop_back();
    while (!cell.empty() && cell.front() == ' ')
      cell.erase(cell.begin());
    cells.push_back(cell);
  }
  return cells;
}
}  // namespace

Particles read_particles_csv(const std::filesystem::path& path, double default_diameter_m,
                             double density_kg_m3) {
  std::ifstream in(path);
  const std::string where = path.string();
  if (!in) throw InputError("particles.file", "cannot open " + where);
  std::string line;
  if (!std::getline(in, line)) throw InputError("particles.file", where + " is empty");
  const auto header = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < header.size(); ++k)
    col[header[k]] = k;
  for (const char* need : {"id", "x", "y", "z", "vx", "vy", "vz"})
    if (!col.contains(need))
      throw InputError("particles.file", where + ": the header has no column '" + need +
                                             "' (expected id,x,y,z,vx,vy,vz[,diameter])");
  const bool has_d = col.contains("diameter");
  Particles p;
  // (id, line) of every row, checked for repeats at the end (a std::set cost 48 bytes a row).
  std::vector<std::pair<std::int64_t, std::size_t>> ids;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const auto cells = split(line);
    auto num = [&](const char* name) {
      const std::size_t k = col.at(name);
      if (k >= cells.size())
        throw InputError("particles.file",
                         where + ":" + std::to_string(line_no) + ": no value for '" + name + "'");
      double v = 0.0;
      const auto& s = cells[k];
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        throw InputError("particles.file", where + ":" + std::to_string(line_no) + ": '" + s +
                                               "' in column '" + name + "' is not a number");
      if (!std::isfinite(v))
        throw InputError("particles.file", where + ":" + std::to_string(line_no) + ": '" + s +
                                               "' in column '" + name + "' is not finite");
      return v;
    };
    const double idv = num("id");
    // Within ±2^53 every integer is a double exactly (and the cast below is defined).
    constexpr double kMaxId = 9007199254740992.0;
    if (std::trunc(idv) != idv || std::abs(idv) > kMaxId)
      throw InputError("particles.file", where + ":" + std::to_string(line_no) +
                                             ": id must be an integer of at most 2^53");
    const auto id = static_cast<std::int64_t>(idv);
    ids.emplace_back(id, line_no);
    const double d = has_d ? num("diameter") : default_diameter_m;
    if (!(d > 0.0))
      throw InputError("particles.file",
                       where + ":" + std::to_string(line_no) + ": diameter must be > 0");
    p.add(id, {num("x"), num("y"), num("z")}, {num("vx"), num("vy"), num("vz")}, d, density_kg_m3);
  }
  if (p.empty()) throw InputError("particles.file", where + " holds no particles");
  std::sort(ids.begin(), ids.end());
  // The first row that repeats an id, in file order: the later line of the earliest repeat.
  std::size_t repeat = 0;
  for (std::size_t k = 1; k < ids.size(); ++k)
    if (ids[k].first == ids[k - 1].first && (repeat == 0 || ids[k].second < repeat))
      repeat = ids[k].second;
  if (repeat > 0)
    throw InputError("particles.file",
                     where + ":" + std::to_string(repeat) + ": id must be a unique integer");
  return p;
}

}  // namespace lfb
