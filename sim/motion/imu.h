#pragma once
// IMU from the trajectory's analytic derivatives, Kalibr noise model. DESIGN.md §4 sim/.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "terrain/config_fields.h"
#include "sim/motion/trajectory.h"

namespace regolith::sim {

struct ImuConfig {
  double rate_hz = 200.0;                        ///< sample rate [Hz]
  double gyro_noise_density = 1.7e-4;            ///< [rad/s/√Hz]
  double accel_noise_density = 2.0e-3;           ///< [m/s²/√Hz]
  double gyro_random_walk = 1.9e-5;              ///< [rad/s²/√Hz]
  double accel_random_walk = 3.0e-3;             ///< [m/s³/√Hz]
  Eigen::Vector3d gyro_bias_init = Eigen::Vector3d::Zero();   ///< [rad/s]
  Eigen::Vector3d accel_bias_init = Eigen::Vector3d::Zero();  ///< [m/s²]
  bool noise = true;                             ///< false: exact values plus the initial biases
  template <class V>
  void VisitFields(V& v) {
    using terrain::config::Bound;
    v.Num("rate_hz", rate_hz, "Hz", Bound::Positive(), "sample rate");
    v.Num("gyro_noise_density", gyro_noise_density, "rad/s/sqrt(Hz)", Bound::NonNegative(), "gyroscope white noise");
    v.Num("accel_noise_density", accel_noise_density, "m/s^2/sqrt(Hz)", Bound::NonNegative(), "accelerometer white noise");
    v.Num("gyro_random_walk", gyro_random_walk, "rad/s^2/sqrt(Hz)", Bound::NonNegative(), "gyroscope bias random walk");
    v.Num("accel_random_walk", accel_random_walk, "m/s^3/sqrt(Hz)", Bound::NonNegative(), "accelerometer bias random walk");
    v.Vec("gyro_bias_init", gyro_bias_init, "rad/s", "gyroscope bias at t = 0");
    v.Vec("accel_bias_init", accel_bias_init, "m/s^2", "accelerometer bias at t = 0");
    v.Flag("noise", noise, "false: exact values plus the initial biases");
  }
  bool IsValid(std::string* why) const;  ///< = config::Validate
};

struct ImuMeasurement {
  int64_t t_ns = 0;
  Eigen::Vector3d gyro;        ///< ω_b + b_g + n_g [rad/s]
  Eigen::Vector3d accel;       ///< R_wbᵀ(a_w − g) + b_a + n_a [m/s²]
  Eigen::Vector3d gyro_bias;   ///< true bias at t [rad/s]
  Eigen::Vector3d accel_bias;  ///< true bias at t [m/s²]
};

const Eigen::Vector3d& GravityWorld();  ///< (0, 0, -9.81)

/// Samples the IMU over [0, duration] at rate_hz, seeded (seed, "imu").
std::vector<ImuMeasurement> SimulateImu(const Trajectory& trajectory, const ImuConfig& config,
                                        uint64_t seed);

}  // namespace regolith::sim
