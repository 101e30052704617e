// libFuzzer target: the EuRoC/ASL dataset reader (slam/io/euroc_reader.h), what `regolith slam`,
// `odometry` and `evaluate` read. The first byte picks one file of a valid tree (euroc_template.h:
// a camera's or the IMU's sensor.yaml, an image list, the IMU or ground-truth CSV), the rest
// replaces it. A tree that opens must hold finite calibration, IMU samples and poses.
#include <cstdint>
#include <string>

#include "slam/io/euroc_reader.h"
#include "tests/fuzz/euroc_template.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using namespace regolith;

void CheckDataset(const slam::io::EurocDataset& d) {
  const auto& c = d.calibration();
  for (double v : {c.fx(), c.baseline_m, d.camera_rate_hz()}) fuzz::CheckFinite(v, "calibration");
  fuzz::CheckPose(c.T_body_cam, "T_body_cam");
  for (const auto& s : d.imu())
    for (int i = 0; i < 3; ++i) fuzz::CheckFinite(s.gyro[i] + s.accel[i], "IMU sample");
  for (const auto& g : d.ground_truth()) fuzz::CheckPose(g.T_world_body, "ground truth");
  for (size_t i = 0; i < d.size(); ++i) d.LoadFrame(i);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = fuzz::SeedDirAsked()) {
    for (size_t i = 0; i < fuzz::kFileCount; ++i)
      fuzz::WriteSeed(dir, "file" + std::to_string(i), static_cast<int>(i), fuzz::kFiles[i].text);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string root = fuzz::ScratchPath("euroc");
  static const bool written = (fuzz::WriteEurocTree(root), true);
  (void)written;
  if (size == 0) return 0;
  const fuzz::TreeFile& file = fuzz::kFiles[data[0] % fuzz::kFileCount];
  const std::string path = root + "/" + file.path;
  fuzz::WriteBytes(path, data + 1, size - 1);
  try {
    CheckDataset(slam::io::EurocDataset::Open(root));
  } catch (const std::exception& e) {
    fuzz::CheckNamesFile(e, root);
  }
  fuzz::WriteText(path, file.text);
  return 0;
}
