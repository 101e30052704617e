// Seconds text from integer nanoseconds and back (TUM, KITTI times.txt): exact at epoch scale,
// negative stamps with one leading sign, malformed stamps named by path:line.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "slam/io/output_writers.h"
#include "slam/io/time_stamp.h"

namespace regolith::slam::io {
namespace {

TEST(TimeStamp, NegativeNanosecondsKeepOneLeadingSign) {
  EXPECT_EQ(SecondsText(-5), "-0.000000005");
  EXPECT_EQ(SecondsText(-1500000000), "-1.500000000");
  EXPECT_EQ(SecondsText(0), "0.000000000");
  EXPECT_EQ(SecondsText(5), "0.000000005");
  EXPECT_EQ(SecondsText(std::numeric_limits<int64_t>::min()), "-9223372036.854775808");
}

TEST(TimeStamp, EpochScaleStampsRoundTripExactly) {
  for (int64_t t : {int64_t{1700000000123456789}, int64_t{1403636579763555584}, int64_t{-5}, int64_t{-1999999999},
                    int64_t{0}, std::numeric_limits<int64_t>::max()}) {
    EXPECT_EQ(ParseSecondsText(SecondsText(t), "test"), t) << SecondsText(t);
  }
  EXPECT_EQ(ParseSecondsText("1403636579.76", "test"), 1403636579760000000) << "short fractions pad";
  EXPECT_EQ(ParseSecondsText("17", "test"), 17000000000) << "no fraction";
}

TEST(TimeStamp, MalformedStampsAreRejectedWithTheirPlace) {
  for (const char* bad : {"", "-", "abc", "1.2.3", "1e9", "1.", ".5", "0.-00000005", "+1.0", "1.0000000001",
                          "9223372037.0", " 1.0"}) {
    try {
      ParseSecondsText(bad, "f.tum:3");
      ADD_FAILURE() << "'" << bad << "' must be rejected";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("f.tum:3: time stamp '"), std::string::npos) << e.what();
    }
  }
}

TEST(TimeStamp, TumWithNegativeAndEpochStampsRoundTrips) {
  std::vector<StampedPose> poses(3);
  poses[0].t_ns = -5;
  poses[1].t_ns = -1000000001;
  poses[2].t_ns = 1700000000000000001;
  const std::string path = ::testing::TempDir() + "/stamps.tum";
  WriteTum(path, poses);
  std::ifstream is(path);
  std::string header, first;
  std::getline(is, header);
  is >> first;
  EXPECT_EQ(first, "-0.000000005") << "the writer must not split the sign into the fraction";
  const auto back = ReadTum(path);
  ASSERT_EQ(back.size(), poses.size());
  for (size_t i = 0; i < poses.size(); ++i) EXPECT_EQ(back[i].t_ns, poses[i].t_ns) << "pose " << i;
}

TEST(TimeStamp, MalformedTumStampNamesFileAndLine) {
  const std::string path = ::testing::TempDir() + "/bad_stamp.tum";
  std::ofstream(path) << "# header\n1.0 0 0 0 0 0 0 1\n12x.5 0 0 0 0 0 0 1\n";
  try {
    ReadTum(path);
    FAIL() << "a malformed stamp must throw";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":3: time stamp '12x.5'"), std::string::npos) << what;
    EXPECT_EQ(what.find("stoll"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace regolith::slam::io
