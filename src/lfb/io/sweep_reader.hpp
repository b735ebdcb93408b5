#pragma once
// A sweep input: a case file with a [sweep] table that names one key and its values, and the
// seeds every point is run with (physics.md §5: at least 3):
//   [sweep]
//   key = "liquid.superficial_velocity_m_s"
//   values = [0.08, 0.10, 0.12]
//   seeds = [1, 2, 3]
// Every (value, seed) is one run of the case with `key = value` and `seed = seed` set on top.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lfb {

struct SweepPlan {
  std::string case_text;            // the file without its [sweep] table
  std::string source;               // the file's name, for messages
  std::string key;                  // section.key
  std::vector<std::string> values;  // each a TOML value as written (0.08, "own_cell", true)
  std::vector<std::string> labels;  // each value as a table shows it (0.08, own_cell, true)
  std::vector<std::uint64_t> seeds;

  /// The --set overrides of run (point, seed), after the user's own.
  std::vector<std::string> overrides(std::size_t point, std::size_t seed,
                                     const std::vector<std::string>& user) const;
};

/// Throws InputError naming sweep.key / sweep.values / sweep.seeds when they are missing, empty,
/// of the wrong type, or name a key the case does not have (the runs themselves are validated
/// by parse_case).
SweepPlan parse_sweep(const std::string& text, const std::string& source);
SweepPlan read_sweep_file(const std::filesystem::path& path);

}  // namespace lfb
