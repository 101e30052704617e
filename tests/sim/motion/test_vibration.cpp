// Ride vibration (issue 14): on a long straight drive at the reference speed, the body's roll,
// pitch and height carry the configured RMS inside the configured band (Welch estimate); the band
// scales with speed; at rest there is none; disabled, the pose is the smooth path's.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "motion_test_util.h"
#include "sim/motion/trajectory.h"

namespace regolith::sim {
namespace {

/// One-sided Welch PSD (Hann, 50 % overlap) of x sampled at fs: (frequency [Hz], density).
std::vector<std::pair<double, double>> Welch(const std::vector<double>& x, double fs, int segment) {
  std::vector<double> psd(segment / 2 + 1, 0.0);
  double window_power = 0.0;
  std::vector<double> w(segment);
  for (int i = 0; i < segment; ++i) {
    w[i] = 0.5 - 0.5 * std::cos(2 * M_PI * i / segment);
    window_power += w[i] * w[i];
  }
  std::vector<std::complex<double>> twiddle(segment);  // e^(-2πi m / N)
  for (int m = 0; m < segment; ++m) twiddle[m] = std::polar(1.0, -2 * M_PI * m / segment);
  int segments = 0;
  std::vector<double> in(segment);
  for (size_t start = 0; start + segment <= x.size(); start += segment / 2, ++segments) {
    double mean = 0.0;
    for (int i = 0; i < segment; ++i) mean += x[start + i] / segment;
    for (int i = 0; i < segment; ++i) in[i] = (x[start + i] - mean) * w[i];
    for (int k = 0; k <= segment / 2; ++k) {  // plain DFT: the test needs no FFT library
      std::complex<double> c = 0.0;
      for (int i = 0; i < segment; ++i) c += in[i] * twiddle[(static_cast<int64_t>(k) * i) % segment];
      psd[k] += (k == 0 || k == segment / 2 ? 1.0 : 2.0) * std::norm(c) / (fs * window_power);
    }
  }
  std::vector<std::pair<double, double>> result;
  for (int k = 0; k <= segment / 2; ++k) result.emplace_back(k * fs / segment, psd[k] / segments);
  return result;
}

PathConfig StraightDrive(double speed, bool vibration) {
  PathConfig c;
  c.start = Eigen::Vector2d(-18.0, 0.0);
  c.speed_mps = speed;
  c.vibration.enabled = vibration;
  c.vibration.seed = 3;
  PathSegment line;
  line.kind = PathSegment::Kind::kLine;
  line.to = Eigen::Vector2d(18.0, 0.0);
  c.segments.push_back(line);
  return c;
}

struct Channels {
  std::vector<double> roll, pitch, z;
};

/// Roll, pitch and body height sampled at fs over the cruise part of the drive (flat ground).
Channels Sample(const Trajectory& trajectory, double fs, double t0, double t1) {
  Channels ch;
  for (double t = t0; t < t1; t += 1.0 / fs) {
    const BodyState s = trajectory.At(static_cast<int64_t>(std::llround(t * 1e9)));
    const Eigen::Matrix3d R = s.T_world_body.linear();
    ch.roll.push_back(std::atan2(R(2, 1), R(2, 2)));
    ch.pitch.push_back(-std::asin(R(2, 0)));
    ch.z.push_back(s.T_world_body.translation().z());
  }
  return ch;
}

double InBandFraction(const std::vector<std::pair<double, double>>& psd, double lo, double hi, double* rms,
                      double* centroid) {
  double total = 0.0, in = 0.0, moment = 0.0;
  const double df = psd[1].first - psd[0].first;
  for (const auto& [f, p] : psd) {
    total += p * df;
    moment += f * p * df;
    if (f >= lo && f <= hi) in += p * df;
  }
  *rms = std::sqrt(total);
  *centroid = moment / total;
  return in / total;
}

TEST(Vibration, HasTheConfiguredRmsAndBandAndScalesWithSpeed) {
  const terrain::Heightfield flat = motion_test::MakeGround([](double, double) { return 0.0; });
  const VibrationConfig vc;
  const double fs = 200.0, df = fs / 1024;
  double centroid_ref = 0.0;
  for (double speed : {vc.reference_speed_mps, 2 * vc.reference_speed_mps}) {
    const Trajectory trajectory(StraightDrive(speed, true), flat);
    const double cruise_from = 5.0, cruise_to = trajectory.duration_s() - 5.0;  // ramps are 2 s at most
    const Channels ch = Sample(trajectory, fs, cruise_from, cruise_to);
    const double scale = speed / vc.reference_speed_mps;
    const double lo = vc.band_min_hz * scale - 2 * df, hi = vc.band_max_hz * scale + 2 * df;
    const std::pair<const std::vector<double>*, double> cases[] = {
        {&ch.roll, vc.roll_pitch_rms_rad}, {&ch.pitch, vc.roll_pitch_rms_rad}, {&ch.z, vc.vertical_rms_m}};
    for (const auto& [signal, rms_expected] : cases) {
      double rms = 0.0, centroid = 0.0;
      const double fraction = InBandFraction(Welch(*signal, fs, 1024), lo, hi, &rms, &centroid);
      EXPECT_NEAR(rms, rms_expected, 0.1 * rms_expected) << "speed " << speed;
      EXPECT_GT(fraction, 0.95) << "power inside the band, speed " << speed;
      if (speed == vc.reference_speed_mps && signal == &ch.roll) centroid_ref = centroid;
      if (speed != vc.reference_speed_mps && signal == &ch.roll) {
        EXPECT_NEAR(centroid / centroid_ref, 2.0, 0.1) << "twice the speed, twice the frequencies";
      }
    }
  }
}

TEST(Vibration, StillAtRestAndOffWhenDisabled) {
  const terrain::Heightfield flat = motion_test::MakeGround([](double, double) { return 0.0; });
  PathConfig c = StraightDrive(0.2, true);
  PathSegment stop;
  stop.kind = PathSegment::Kind::kStop;
  stop.duration_s = 4.0;
  c.segments.insert(c.segments.begin(), stop);
  const Trajectory trajectory(c, flat);
  const BodyState a = trajectory.At(1000000000), b = trajectory.At(3000000000);
  EXPECT_TRUE(a.T_world_body.isApprox(b.T_world_body, 1e-15)) << "standing still";
  EXPECT_LT(a.omega_body.norm(), 1e-15);
  EXPECT_LT(a.v_world.norm(), 1e-15);
  const Trajectory smooth(StraightDrive(0.2, false), flat);
  const BodyState s = smooth.At(60000000000);
  EXPECT_NEAR(s.T_world_body.translation().z(), c.body_height_m, 1e-9) << "no vibration: flat ride";
  EXPECT_LT(s.omega_body.norm(), 1e-9);
  VibrationConfig bad;
  bad.band_max_hz = 0.5;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("band_max_hz"), std::string::npos) << why;
}

}  // namespace
}  // namespace regolith::sim
