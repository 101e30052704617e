#pragma once
// A small valid EuRoC/ASL tree for the fuzz targets that read datasets: two 64×48 stereo frames
// with pinhole cameras (rectified, as regolith writes them), two IMU samples around them, two
// ground-truth rows and kitti/times.txt. Each file is one of kFiles; a target replaces one with
// the fuzzer's bytes, reads, and puts the original back.
#include <opencv2/imgcodecs.hpp>
#include <filesystem>
#include <fstream>
#include <string>

namespace regolith::fuzz {

struct TreeFile {
  const char* path;  ///< relative to the tree's root
  const char* text;
};

inline constexpr TreeFile kFiles[] = {
    {"mav0/cam0/sensor.yaml",
     "sensor_type: camera\nT_BS:\n  cols: 4\n  rows: 4\n  data: [0, 0, 1, 0.1, -1, 0, 0, 0, 0, -1, 0, 0.2, 0, 0, 0, 1]\n"
     "rate_hz: 10\nresolution: [64, 48]\ncamera_model: pinhole\nintrinsics: [50, 50, 31.5, 23.5]\n"
     "distortion_model: radial-tangential\ndistortion_coefficients: [0, 0, 0, 0]\n"},
    {"mav0/cam1/sensor.yaml",
     "sensor_type: camera\nT_BS:\n  cols: 4\n  rows: 4\n  data: [0, 0, 1, 0.1, -1, 0, 0, -0.2, 0, -1, 0, 0.2, 0, 0, 0, 1]\n"
     "rate_hz: 10\nresolution: [64, 48]\ncamera_model: pinhole\nintrinsics: [50, 50, 31.5, 23.5]\n"
     "distortion_model: radial-tangential\ndistortion_coefficients: [0, 0, 0, 0]\n"},
    {"mav0/imu0/sensor.yaml",
     "sensor_type: imu\nT_BS:\n  cols: 4\n  rows: 4\n  data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n"
     "rate_hz: 200\ngyroscope_noise_density: 1.6968e-04\ngyroscope_random_walk: 1.9393e-05\n"
     "accelerometer_noise_density: 2.0e-3\naccelerometer_random_walk: 3.0e-3\n"},
    {"mav0/cam0/data.csv", "#timestamp [ns],filename\n1000000000,1000000000.png\n1100000000,1100000000.png\n"},
    {"mav0/cam1/data.csv", "#timestamp [ns],filename\n1000000000,1000000000.png\n1100000000,1100000000.png\n"},
    {"mav0/imu0/data.csv",
     "#timestamp [ns],w_x,w_y,w_z,a_x,a_y,a_z\n995000000,0.01,-0.02,0.003,0.1,0.2,9.81\n"
     "1105000000,0.01,-0.02,0.003,0.1,0.2,9.81\n"},
    {"mav0/state_groundtruth_estimate0/data.csv",
     "#timestamp,p_x,p_y,p_z,q_w,q_x,q_y,q_z,v_x,v_y,v_z,bw_x,bw_y,bw_z,ba_x,ba_y,ba_z\n"
     "1000000000,0,0,0,1,0,0,0,0.5,0,0,0,0,0,0,0,0\n1100000000,0.05,0,0,0.9998,0,0,0.02,0.5,0,0,0,0,0,0,0,0\n"},
    {"kitti/times.txt", "1.000000000\n1.100000000\n"},
};
inline constexpr size_t kFileCount = sizeof(kFiles) / sizeof(kFiles[0]);

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

/// Writes the whole tree under `root` (replacing what is there).
inline void WriteEurocTree(const std::filesystem::path& root) {
  std::filesystem::remove_all(root);
  for (const TreeFile& f : kFiles) WriteText(root / f.path, f.text);
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(90));
  for (const char* cam : {"cam0", "cam1"}) {
    std::filesystem::create_directories(root / "mav0" / cam / "data");
    for (const char* name : {"1000000000.png", "1100000000.png"})
      cv::imwrite((root / "mav0" / cam / "data" / name).string(), image);
  }
}

}  // namespace regolith::fuzz
