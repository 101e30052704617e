// Injected faults (issue 33, item 6): each fault is applied exactly as configured: the listed
// frames are the dropped ones, an IMU gap removes exactly its interval, dust attenuates where
// its pattern says by the pattern's amount, blackout / saturation / a failed camera act on the
// images and the time they are configured for; `--fault` specs parse or fail with one clear line.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim/faults/fault_injector.h"

namespace regolith::sim {
namespace {

StereoPair Pair(int value, int k) {
  StereoPair p;
  p.left.image = cv::Mat(40, 60, CV_8UC1, cv::Scalar(value));
  p.right.image = cv::Mat(40, 60, CV_8UC1, cv::Scalar(value + 1));
  p.left.image.at<uint8_t>(0, 0) = static_cast<uint8_t>(k);  // frames differ
  p.right.image.at<uint8_t>(0, 0) = static_cast<uint8_t>(k + 100);
  return p;
}

TEST(FaultSpec, ParsesEveryKindAndItsKeys) {
  const FaultConfig drop = ParseFaultSpec("drop_frames:frames=3;4;10-12");
  EXPECT_EQ(drop.kind, FaultKind::kDropFrames);
  EXPECT_EQ(drop.frames, (std::vector<int>{3, 4, 10, 11, 12}));
  const FaultConfig fail = ParseFaultSpec("camera_fail:camera=left,mode=frozen,from_s=4,duration_s=2.5");
  EXPECT_EQ(fail.camera, FaultCamera::kLeft);
  EXPECT_EQ(fail.mode, CameraFailMode::kFrozen);
  EXPECT_DOUBLE_EQ(fail.from_s, 4.0);
  EXPECT_DOUBLE_EQ(fail.duration_s, 2.5);
  const FaultConfig dust = ParseFaultSpec("dust:camera=both,spots=5,radius_px=12,opacity=0.5,from_s=1");
  EXPECT_EQ(dust.spots, 5);
  EXPECT_DOUBLE_EQ(dust.opacity, 0.5);
  EXPECT_EQ(ParseFaultSpec("imu_gap:from_s=2,duration_s=0.5").kind, FaultKind::kImuGap);
  EXPECT_DOUBLE_EQ(ParseFaultSpec("saturate:from_s=1,duration_s=1,gain=8").gain, 8.0);
}

TEST(FaultSpec, BadSpecsFailWithOneLineNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"smoke:from_s=1", "not one of"},
      {"blackout:from_s=1,gain=3", "'gain' is not a key of blackout"},
      {"blackout:from_s=abc", "from_s=abc: not a number"},
      {"blackout:from_s=-1", "from_s: -1"},
      {"drop_frames:rate=0.1,frames=3", "not both"},
      {"drop_frames:", "needs a rate"},
      {"drop_frames:frames=4-2", "runs backwards"},
      {"drop_frames:frames=x", "not a frame index"},
      {"camera_fail:camera=both,from_s=1", "takes one camera"},
      {"dust:spots=2.5", "not an integer"},
      {"imu_gap:duration_s=nan", "not a number"},
      {"blackout", "over the whole sequence"}};
  for (const auto& [spec, why] : bad) {
    try {
      ParseFaultSpec(spec);
      ADD_FAILURE() << spec << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(why), std::string::npos) << spec << " -> " << msg;
      EXPECT_EQ(msg.find("--fault " + spec), 0u) << "names the spec: " << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
    }
  }
}

TEST(FaultInjector, DropsExactlyTheListedFramesAndARateIsSeeded) {
  FaultInjector listed({ParseFaultSpec("drop_frames:frames=2;5-7")}, 1, 0.45);
  std::vector<int> dropped;
  for (int k = 0; k < 20; ++k)
    if (listed.Drop(k, 0.1 * k)) dropped.push_back(k);
  EXPECT_EQ(dropped, (std::vector<int>{2, 5, 6, 7}));
  EXPECT_EQ(listed.tallies()[0].frames_dropped, 4);
  EXPECT_DOUBLE_EQ(listed.tallies()[0].first_s, 0.2);
  EXPECT_DOUBLE_EQ(listed.tallies()[0].last_s, 0.7);

  FaultConfig rate = ParseFaultSpec("drop_frames:rate=0.2,from_s=10,duration_s=100");
  FaultInjector a({rate}, 7, 0.45), b({rate}, 7, 0.45), c({rate}, 8, 0.45);
  int n = 0, differ = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.1 * k;
    const bool da = a.Drop(k, t);
    EXPECT_EQ(da, b.Drop(k, t)) << "same seed, same drops (frame " << k << ")";
    differ += da != c.Drop(k, t);
    if (t < 10.0) {
      EXPECT_FALSE(da) << "frame " << k << " is before from_s";
    }
    n += da;
  }
  EXPECT_NEAR(n / 1000.0, 0.2, 0.04) << "drop rate over the 1000 frames of the window";
  EXPECT_GT(differ, 100) << "another seed drops other frames";
}

TEST(FaultInjector, ImuGapRemovesExactlyItsInterval) {
  std::vector<ImuMeasurement> imu;
  for (int i = 0; i < 1000; ++i) {  // 200 Hz for 5 s
    ImuMeasurement m;
    m.t_ns = static_cast<int64_t>(i) * 5000000;
    imu.push_back(m);
  }
  FaultInjector gap({ParseFaultSpec("imu_gap:from_s=2,duration_s=0.5")}, 1, 0.45);
  const std::vector<ImuMeasurement> kept = gap.FilterImu(imu);
  EXPECT_EQ(kept.size(), 900u) << "[2, 2.5) s at 200 Hz is 100 samples";
  EXPECT_EQ(gap.tallies()[0].imu_removed, 100);
  for (const auto& m : kept) {
    const double t = 1e-9 * m.t_ns;
    EXPECT_FALSE(t >= 2.0 && t < 2.5) << "sample at " << t << " s survived";
  }
  std::set<int64_t> kept_t;
  for (const auto& m : kept) kept_t.insert(m.t_ns);
  EXPECT_TRUE(kept_t.count(1995000000) && kept_t.count(2500000000)) << "the samples at either end of the gap stay";
}

TEST(FaultInjector, BlackoutSaturationAndCameraFailureActOnlyInTheirTime) {
  FaultInjector inj({ParseFaultSpec("blackout:from_s=1,duration_s=0.5"), ParseFaultSpec("saturate:from_s=2,duration_s=0.5,gain=4"),
                     ParseFaultSpec("camera_fail:camera=right,mode=frozen,from_s=3,duration_s=1"),
                     ParseFaultSpec("camera_fail:camera=left,mode=black,from_s=5")},
                    1, 0.5);
  cv::Mat frozen_right;
  for (int k = 0; k < 60; ++k) {
    const double t = 0.1 * k;
    StereoPair p = Pair(60, k);
    const StereoPair original = p;
    const cv::Mat right_before = p.right.image.clone();
    inj.Apply(k, t, &p);
    if (t >= 1.0 - 1e-9 && t < 1.5 - 1e-9) {
      EXPECT_EQ(cv::countNonZero(p.left.image) + cv::countNonZero(p.right.image), 0) << "blackout at " << t;
    } else if (t >= 2.0 - 1e-9 && t < 2.5 - 1e-9) {
      // gain 4, gamma 0.5: 60 -> 60 * 4^0.5 = 120 (linear signal times 4).
      EXPECT_EQ(p.left.image.at<uint8_t>(10, 10), 120) << "saturate at " << t;
      EXPECT_EQ(p.right.image.at<uint8_t>(10, 10), 122);
    } else if (t >= 3.0 - 1e-9 && t < 4.0 - 1e-9) {
      if (frozen_right.empty()) frozen_right = p.right.image.clone();
      EXPECT_EQ(cv::norm(p.right.image, frozen_right, cv::NORM_INF), 0) << "right frozen at " << t;
      EXPECT_EQ(p.right.image.at<uint8_t>(0, 0), 129) << "on the image of frame 29, the last before 3 s";
      EXPECT_EQ(cv::norm(p.left.image, original.left.image, cv::NORM_INF), 0) << "left untouched";
    } else if (t >= 5.0 - 1e-9) {
      EXPECT_EQ(cv::countNonZero(p.left.image), 0) << "left black from 5 s to the end";
      EXPECT_EQ(cv::norm(p.right.image, right_before, cv::NORM_INF), 0);
    } else {
      EXPECT_EQ(cv::norm(p.left.image, original.left.image, cv::NORM_INF) + cv::norm(p.right.image, right_before, cv::NORM_INF), 0)
          << "no fault at " << t;
    }
  }
  EXPECT_EQ(inj.tallies()[0].frames_altered, 5);
  EXPECT_EQ(inj.tallies()[1].frames_altered, 5);
  EXPECT_EQ(inj.tallies()[2].frames_altered, 10);
  EXPECT_EQ(inj.tallies()[3].frames_altered, 10);
}

TEST(FaultInjector, DustAttenuatesWhereThePatternSays) {
  const FaultConfig dust = ParseFaultSpec("dust:camera=left,spots=6,radius_px=10,opacity=0.9,from_s=0.5");
  const cv::Mat t = DustTransmission(dust, 3, 60, 40);
  double lo = 1, hi = 0;
  cv::minMaxLoc(t, &lo, &hi);
  EXPECT_DOUBLE_EQ(hi, 1.0) << "clean lens between the spots";
  EXPECT_LT(lo, 1.0 - 0.5 * 0.9 * 0.5) << "a spot centre attenuates by at least half the smallest opacity";
  EXPECT_GE(lo, 0.0);
  EXPECT_EQ(cv::norm(t, DustTransmission(dust, 3, 60, 40), cv::NORM_INF), 0.0) << "seeded";
  EXPECT_GT(cv::norm(t, DustTransmission(dust, 4, 60, 40), cv::NORM_INF), 0.0) << "another seed, another pattern";

  // The injector's pattern is the one of its seed for fault 0; the image is in_dn * T^gamma.
  FaultInjector inj({dust}, 11, 0.5);
  StereoPair before = Pair(200, 1), p = Pair(200, 1);
  inj.Apply(0, 0.0, &p);
  EXPECT_EQ(cv::norm(p.left.image, before.left.image, cv::NORM_INF), 0.0) << "before from_s: clean";
  inj.Apply(10, 1.0, &p);
  EXPECT_EQ(cv::norm(p.right.image, before.right.image, cv::NORM_INF), 0.0) << "the right camera is clean";
  int attenuated = 0;
  cv::Mat diff;
  cv::absdiff(p.left.image, before.left.image, diff);
  attenuated = cv::countNonZero(diff);
  EXPECT_GT(attenuated, 20) << "some pixels lie under dust";
  EXPECT_LT(attenuated, 60 * 40) << "and some do not";
  // Every pixel is 200 * T^gamma (rounded) of the injector's own pattern, T = 1 untouched.
  const cv::Mat& T = inj.dust_pattern(0);
  ASSERT_FALSE(T.empty());
  int checked = 0;
  for (int v = 1; v < 40; ++v)
    for (int u = 1; u < 60; ++u) {
      const double tr = T.at<float>(v, u);
      EXPECT_EQ(p.left.image.at<uint8_t>(v, u), std::lround(200.0 * std::sqrt(tr))) << "(" << u << ", " << v << ") T " << tr;
      checked += tr < 1.0;
    }
  EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace regolith::sim
