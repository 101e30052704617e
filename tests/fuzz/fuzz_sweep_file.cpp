// libFuzzer target: the sweep file reader (scenarios/sweep.h). The input stands in the shipped
// sweeps' folder, so `base: ../revisit.yaml` reads the shipped scenario as a user's sweep would.
#include <cstdint>
#include <string>

#include "scenarios/sweep.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kFile = REGOLITH_SOURCE_DIR "/scenarios/sweeps/fuzz_input.yaml";
  regolith::fuzz::ReadBothForms(data, size, kFile, regolith::scenarios::ParseSweepText);
  return 0;
}
