// libFuzzer target: `lfb check` on an arbitrary input file. Whatever the bytes, check must either
// accept the case or refuse it with an InputError (exit status 2); anything else escaping it (a
// crash, another exception, a sanitizer report, a hang) is a finding.
//
// Lines "#set section.key=value" in the input are also passed as --set overrides (they stay TOML
// comments), so the override parser is fuzzed with the file.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace fs = std::filesystem;

namespace {
fs::path scratch_dir;
}

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  scratch_dir = fs::temp_directory_path() / ("lfb_fuzz_check." + std::to_string(::getpid()));
  fs::create_directories(scratch_dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lfb::app::CheckOptions opt;
  opt.input = (scratch_dir / "case.toml").string();
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("#set ", 0) == 0) opt.overrides.push_back(line.substr(5));
  {
    std::ofstream out(opt.input, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  }
  const int status = lfb::app::check_command(opt);
  if (status != 0 && status != 2) __builtin_trap();  // check knows no other outcome
  return 0;
}
