// `regolith evaluate`'s metrics on files: ATE against a hand-computed case (the value evo_ape
// --align reports for it), stamp formats, association, and loops against frame_overlap.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "scenarios/evaluate.h"
#include "slam/io/output_writers.h"
#include "slam/io/time_stamp.h"
#include "tests/fuzz/euroc_template.h"

namespace regolith::scenarios {
namespace {

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("regolith_eval_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

Eigen::Isometry3d At(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

// Square corners 2 m apart, ground truth at z = 0. The estimate moves corners 0 and 3 up by d and
// 1 and 2 down by d: that pattern is orthogonal to every rotation and translation of the square
// (Σ x·dz = Σ y·dz = Σ dz = 0), so the optimal alignment leaves it and ATE = d exactly. The whole
// estimate is then moved rigidly (yaw 30°, offset), which alignment must undo.
constexpr double kD = 0.1;
void WriteCase(const std::string& dir, bool ns_stamps) {
  const int64_t t0 = 1700000000000000000;
  const double xy[4][2] = {{0, 0}, {2, 0}, {0, 2}, {2, 2}};
  const double dz[4] = {kD, -kD, -kD, kD};
  Eigen::Isometry3d M = At(5, -3, 1);
  M.linear() = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::ofstream gt(dir + "/groundtruth.tum"), est(dir + "/est.tum");
  for (int i = 0; i < 4; ++i) {
    const int64_t t = t0 + i * 100000000;
    gt << slam::io::SecondsText(t) << ' ' << xy[i][0] << ' ' << xy[i][1] << " 0 0 0 0 1\n";
    const Eigen::Vector3d p = M * Eigen::Vector3d(xy[i][0], xy[i][1], dz[i]);
    const Eigen::Quaterniond q(M.linear());
    const std::string stamp = ns_stamps ? std::to_string(t + 2000000) : slam::io::SecondsText(t + 2000000);  // 2 ms late
    est.precision(12);
    est << stamp << ' ' << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' '
        << q.w() << '\n';
  }
}

TEST(Evaluate, AteEqualsTheHandComputedValueAfterAlignment) {
  for (bool ns : {false, true}) {
    const std::string dir = TempDir(ns ? "ns" : "s");
    WriteCase(dir, ns);
    const nlohmann::json r = EvaluateTrajectory(dir, dir + "/est.tum", "", EvaluateOptions{});
    EXPECT_EQ(r["associated"].get<int>(), 4) << (ns ? "ns stamps" : "second stamps");
    EXPECT_NEAR(r["ate_rmse_m"].get<double>(), kD, 1e-6) << (ns ? "ns stamps" : "second stamps");
    // The estimate is the truth turned about z: no roll/pitch error; 6 m of path has no 10 m pair.
    EXPECT_NEAR(r["roll_pitch_rmse_deg"].get<double>(), 0.0, 1e-6);
    EXPECT_EQ(r["drift_10m"]["count"].get<int>(), 0);
  }
}

TEST(Evaluate, PosesWithoutAGroundTruthStampWithinTheWindowAreNotAssociated) {
  const std::string dir = TempDir("window");
  WriteCase(dir, false);
  EvaluateOptions options;
  options.max_time_difference_s = 0.001;  // the estimate is 2 ms late
  EXPECT_THROW(EvaluateTrajectory(dir, dir + "/est.tum", "", options), std::runtime_error);
}

TEST(Evaluate, MalformedTrajectoryNamesFileAndLine) {
  const std::string dir = TempDir("bad");
  std::ofstream(dir + "/est.tum") << "# header\n1.0 2 3\n";
  try {
    slam::io::ReadTum(dir + "/est.tum");
    FAIL() << "a short line must be rejected";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("est.tum:2"), std::string::npos) << e.what();
  }
}

std::string ReadError(const std::string& path, const std::string& format, const std::string& dataset = "") {
  try {
    ReadTrajectory(path, format, dataset);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// Found by tools/fuzz (fuzz_trajectory): a KITTI row whose 3x3 block is no rotation was read as a
// pose (here a shear of 4), and a EuRoC row with a zero quaternion too (TUM refused it; NaN and
// inf do not parse as numbers in either).
TEST(Evaluate, TrajectoryRowsThatAreNoPoseAreRejectedNamingFileAndLine) {
  const std::string dir = TempDir("no_pose");
  fuzz::WriteEurocTree(dir + "/dataset");  // the frame stamps of kitti/times.txt and the rig
  std::ofstream(dir + "/shear.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 4 0 1 0\n";
  EXPECT_NE(ReadError(dir + "/shear.txt", "kitti", dir + "/dataset").find("shear.txt:2: the left 3x3 block is not a rotation"),
            std::string::npos);
  std::ofstream(dir + "/good.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n0.9999999 -0.0001 0 0.05 0.0001 0.9999999 0 0 0 0 1 0\n";
  const auto kitti = ReadTrajectory(dir + "/good.txt", "kitti", dir + "/dataset");
  ASSERT_EQ(kitti.size(), 2u) << "six to nine digits of a rotation are one";
  const Eigen::Matrix3d R = kitti[1].T_world_body.linear();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12) << "made exactly a rotation";
  for (const char* row : {"1000000000,0,0,0,nan,0,0,0", "1000000000,0,0,0,0,0,0,0", "1000000000,inf,0,0,1,0,0,0"}) {
    std::ofstream(dir + "/est.csv") << "#t,x,y,z,qw,qx,qy,qz\n" << row << "\n";
    EXPECT_NE(ReadError(dir + "/est.csv", "euroc").find("est.csv:2: "), std::string::npos) << row;
  }
  std::ofstream(dir + "/est.csv") << "#t,x,y,z,qw,qx,qy,qz\n1000000000,0,0,0,0,0,0,0\n";
  EXPECT_NE(ReadError(dir + "/est.csv", "euroc").find("est.csv:2: not a finite pose with a unit quaternion"),
            std::string::npos)
      << "a zero quaternion: " << ReadError(dir + "/est.csv", "euroc");
}

TEST(Evaluate, LoopsAreScoredAgainstFrameOverlap) {
  const std::string dir = TempDir("loops");
  const int64_t a = 1700000000000000000, b = a + 60000000000LL, c = a + 1000000000LL, d = a + 90000000000LL;
  std::ofstream(dir + "/frame_overlap.csv") << "#frame_i,frame_j,t_i [ns],t_j [ns],overlap,camera_distance [m],heading_difference [deg]\n"
                                            << "0,600," << a << ',' << b << ",0.8,0.1,2\n"
                                            << "10,900," << c << ',' << d << ",0.5,0.3,4\n";
  std::ofstream(dir + "/loops.csv") << "t_a,t_b\n"
                                    << slam::io::SecondsText(b) << ',' << slam::io::SecondsText(a) << '\n'  // correct, either order
                                    << slam::io::SecondsText(a + 5000000000LL) << ',' << slam::io::SecondsText(d) << '\n';  // false
  const nlohmann::json l = EvaluateFrameLoops(dir, dir + "/loops.csv", EvaluateOptions{});
  EXPECT_EQ(l["correct"].get<int>(), 1);
  EXPECT_EQ(l["false_constraints"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(l["loop_precision"].get<double>(), 0.5);
  EXPECT_EQ(l["should_match_pairs"].get<int>(), 2);
  EXPECT_DOUBLE_EQ(l["loop_recall"].get<double>(), 0.5);
}

}  // namespace
}  // namespace regolith::scenarios
