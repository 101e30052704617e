// libFuzzer target: the hunt file reader (scenarios/hunt.h). The input stands in the shipped
// hunts' folder, so `base: ../revisit.yaml` reads the shipped scenario as a user's hunt would.
#include <cstdint>
#include <string>

#include "scenarios/hunt.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kFile = REGOLITH_SOURCE_DIR "/scenarios/hunts/fuzz_input.yaml";
  regolith::fuzz::ReadBothForms(data, size, kFile, regolith::scenarios::ParseHuntText);
  return 0;
}
