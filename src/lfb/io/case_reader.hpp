#pragma once
// TOML input → Case. Every key is checked: unknown keys (with a "did you mean"), wrong types and
// out-of-range values raise InputError naming the key, before anything is run or written.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "lfb/sim/case.hpp"

namespace lfb {

/// Parses and validates a case from TOML text. `source` names the text in messages (a path or
/// "<default case>"). `overrides` are "section.key=value" strings applied on top of the text, as
/// if written in it (TOML syntax for the value: 0.2, "hertz", true).
Case parse_case(std::string_view toml_text, const std::string& source,
                const std::vector<std::string>& overrides = {});

/// Reads the file and parses it as parse_case does.
Case read_case_file(const std::filesystem::path& path,
                    const std::vector<std::string>& overrides = {});

/// The case as TOML with every value written out (the run directory's case.toml); parse_case of
/// this text gives the same case back.
std::string to_toml(const Case& c);

/// Whether `case_toml` (a run directory's case.toml, or the case a checkpoint holds) describes
/// case c. Both go through this reader, so a case written by an earlier lfb that knew fewer keys
/// still matches: the keys added since take their defaults, and a key is only ever added with a
/// default that keeps what lfb did before it. False when the text cannot be read as a case.
bool describes_case(std::string_view case_toml, const Case& c);

/// Checks the whole case for consistency (time step against contact time, particles against
/// column, ...). parse_case calls it; tests that build a Case by hand may too.
void validate(const Case& c);

}  // namespace lfb
