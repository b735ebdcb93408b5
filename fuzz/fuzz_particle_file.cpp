// libFuzzer target: a particle file (the CSV that `particles.initial = "file"` reads) with
// arbitrary bytes, loaded into the default case's column. It must be accepted or refused with an
// InputError; nothing else may escape.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "lfb/core/error.hpp"
#include "lfb/embedded_cases.hpp"
#include "lfb/io/case_reader.hpp"
#include "lfb/io/initial_state.hpp"

namespace fs = std::filesystem;

namespace {
fs::path scratch_dir;
lfb::Case file_case;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  scratch_dir = fs::temp_directory_path() / ("lfb_fuzz_particles." + std::to_string(::getpid()));
  fs::create_directories(scratch_dir);
  file_case = lfb::parse_case(lfb::kDefaultCaseToml, "<default case>");
  file_case.particles.initial = "file";
  file_case.particles.file = (scratch_dir / "particles.csv").string();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(file_case.particles.file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)lfb::make_initial_particles(file_case, scratch_dir.string());
  } catch (const lfb::InputError&) {
    // refused with a message: the expected outcome for most inputs
  }
  return 0;
}
