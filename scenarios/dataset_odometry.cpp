#include "scenarios/dataset_odometry.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "slam/frontend/vio/vio_odometry.h"

namespace regolith::scenarios {
namespace {

using Clock = std::chrono::steady_clock;

std::ofstream Open(const std::string& path) {
  std::ofstream os(path);
  if (!os) throw std::runtime_error(path + ": cannot write");
  os.precision(12);
  return os;
}

}  // namespace

OdometryRunResult RunVioOnDataset(const slam::io::EurocDataset& dataset, const SlamSettings& settings, int max_frames,
                                  const std::function<void(int, int)>& progress) {
  if (!dataset.imu_coverage_issue().empty()) throw std::invalid_argument(dataset.imu_coverage_issue());
  const auto start = Clock::now();
  slam::VioOdometry vio(settings.vio, dataset.calibration());
  if (dataset.has_ground_truth()) vio.SetInitialPose(dataset.ground_truth().front().T_world_body);
  OdometryRunResult run;
  const int total = max_frames > 0 ? std::min<int>(max_frames, dataset.size()) : static_cast<int>(dataset.size());
  const auto& imu = dataset.imu();
  size_t next_imu = 0;
  for (int i = 0; i < total; ++i) {
    const int64_t t_ns = dataset.frame_time_ns(i);
    for (; next_imu < imu.size() && imu[next_imu].t_ns <= t_ns; ++next_imu) vio.ProcessImu(imu[next_imu]);
    const slam::StereoFrame frame = dataset.LoadFrame(i);
    const auto t0 = Clock::now();
    const slam::OdometryEstimate est = vio.ProcessFrame(frame);
    run.odometry_s += std::chrono::duration<double>(Clock::now() - t0).count();
    ++run.frames;
    if (est.valid) {
      run.rows.push_back({t_ns, est.T_odom_body, vio.velocity(), vio.gyro_bias(), vio.accel_bias(), est.cov});
    } else {
      ++run.invalid;
    }
    if (progress) progress(i + 1, total);
  }
  for (const auto& loss : vio.losses()) run.losses.push_back({loss.t_ns, loss.reason});
  run.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

void WriteOdometryOutputs(const OdometryRunResult& run, const SlamSettings& settings, const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create output folder: " + ec.message());
  std::vector<slam::io::StampedPose> poses;
  for (const auto& r : run.rows) poses.push_back({r.t_ns, r.T_odom_body});
  slam::io::WriteTum(out_dir + "/trajectory.tum", poses);
  std::ofstream biases = Open(out_dir + "/biases.csv");
  biases << "t_ns,vx_mps,vy_mps,vz_mps,bgx_rps,bgy_rps,bgz_rps,bax_mps2,bay_mps2,baz_mps2,"
            "sigma_rot_rad,sigma_pos_m\n";
  for (const auto& r : run.rows) {
    biases << r.t_ns;
    for (const auto* v : {&r.velocity, &r.gyro_bias, &r.accel_bias})
      for (int k = 0; k < 3; ++k) biases << ',' << (*v)[k];
    biases << ',' << std::sqrt(r.cov.topLeftCorner<3, 3>().trace()) << ',' << std::sqrt(r.cov.bottomRightCorner<3, 3>().trace())
           << '\n';
  }
  std::ofstream losses = Open(out_dir + "/losses.csv");
  losses << "t_ns,reason\n";
  for (const auto& l : run.losses) losses << l.t_ns << ",\"" << l.reason << "\"\n";
  std::ofstream config = Open(out_dir + "/config.yaml");
  config << "# values in effect for this run\n" << SlamSettingsToYaml(settings) << '\n';
  if (!biases || !losses || !config) throw std::runtime_error(out_dir + ": write failed");
}

}  // namespace regolith::scenarios
