#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "slam/io/output_writers.h"

namespace regolith::slam::io {
namespace {

TEST(OutputWriters, TumRoundTripKeepsNanosecondsAndPoses) {
  std::vector<StampedPose> poses;
  for (int i = 0; i < 5; ++i) {
    StampedPose p;
    p.t_ns = 1234567890123LL + i * 100000001LL;
    p.T_world_body.linear() = Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    p.T_world_body.translation() = Eigen::Vector3d(i, -2.5 * i, 0.125);
    poses.push_back(p);
  }
  const std::string path = ::testing::TempDir() + "/poses.tum";
  WriteTum(path, poses);
  const auto back = ReadTum(path);
  ASSERT_EQ(back.size(), poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(back[i].t_ns, poses[i].t_ns) << "pose " << i;
    EXPECT_TRUE(back[i].T_world_body.isApprox(poses[i].T_world_body, 1e-8)) << "pose " << i;
  }
}

TEST(OutputWriters, MalformedTumNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "/bad.tum";
  std::ofstream(path) << "# header\n1.0 0 0 0 0 0 0 1\n2.0 0 0\n";
  try {
    ReadTum(path);
    FAIL() << "a short line must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
  }
}

TEST(OutputWriters, PlyHeaderAndSizeMatchThePoints) {
  const std::string path = ::testing::TempDir() + "/cloud.ply";
  WritePly(path, {{Eigen::Vector3f(1, 2, 3), 10}, {Eigen::Vector3f(-1, 0, 0.5f), 200}});
  std::ifstream is(path, std::ios::binary);
  std::string header, line;
  while (std::getline(is, line) && line != "end_header") header += line + "\n";
  EXPECT_NE(header.find("element vertex 2"), std::string::npos) << header;
  const auto header_bytes = header.size() + std::string("end_header\n").size();
  EXPECT_EQ(std::filesystem::file_size(path), header_bytes + 2 * (3 * sizeof(float) + 3));
}

TEST(OutputWriters, TumReadsNanosecondStampsAndRejectsNonFinitePoses) {
  const std::string path = ::testing::TempDir() + "/other_system.tum";
  std::ofstream(path) << "1700000000100000000 1 2 3 0 0 0 2\n1700000000.2 1 2 3 0 0 0 1\n";
  const auto poses = ReadTum(path);
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].t_ns, 1700000000100000000) << "integer nanoseconds, as EuRoC stamps";
  EXPECT_EQ(poses[1].t_ns, 1700000000200000000);
  EXPECT_TRUE(poses[0].T_world_body.linear().isIdentity(1e-12)) << "the quaternion is normalised";
  for (const char* bad : {"1.0 nan 0 0 0 0 0 1\n", "1.0 0 0 0 0 0 0 0\n"}) {  // NaN, zero quaternion
    std::ofstream(path) << "0.5 0 0 0 0 0 0 1\n" << bad;
    try {
      ReadTum(path);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("other_system.tum:2: "), std::string::npos) << e.what();
    }
  }
}

TEST(OutputWriters, UnwritablePathIsNamed) {
  EXPECT_THROW(WriteTum("/nonexistent/dir/t.tum", {}), std::runtime_error);
  EXPECT_THROW(WritePly("/nonexistent/dir/c.ply", {}), std::runtime_error);
}

}  // namespace
}  // namespace regolith::slam::io
