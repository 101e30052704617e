// libFuzzer target: the trajectory readers of `regolith evaluate` and `regolith compare`
// (scenarios/evaluate.h ReadTrajectory): the first byte picks TUM, EuRoC CSV or KITTI (against
// the small dataset of euroc_template.h, whose kitti/times.txt gives the stamps). Every pose read
// must be finite with a rotation that is one.
#include <cstdint>
#include <string>

#include "scenarios/evaluate.h"
#include "tests/fuzz/euroc_template.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = regolith::fuzz::SeedDirAsked()) {
    using regolith::fuzz::WriteSeed;
    WriteSeed(dir, "tum", 0, "# t x y z qx qy qz qw\n1.0 0 0 0 0 0 0 1\n1.1 0.05 0.01 0 0 0 0.02 0.9998\n");
    WriteSeed(dir, "euroc", 1, "#t,x,y,z,qw,qx,qy,qz\n1000000000,0,0,0,1,0,0,0\n1100000000,0.05,0,0,0.9998,0,0,0.02\n");
    WriteSeed(dir, "kitti", 2, "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0.05 0 1 0 0 0 0 1 0\n");
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace regolith;
  static const std::string dataset = fuzz::ScratchPath("trajectory_dataset");
  static const bool written = (fuzz::WriteEurocTree(dataset), true);
  (void)written;
  if (size == 0) return 0;
  static const char* kFormats[] = {"tum", "euroc", "kitti"};
  const std::string format = kFormats[data[0] % 3];
  const std::string path = fuzz::ScratchPath("trajectory." + format);
  fuzz::WriteBytes(path, data + 1, size - 1);
  try {
    for (const auto& p : scenarios::ReadTrajectory(path, format, dataset)) fuzz::CheckPose(p.T_world_body, format + " pose");
  } catch (const std::exception& e) {
    fuzz::CheckNamesFile(e, path);
  }
  return 0;
}
