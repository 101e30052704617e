#include <gtest/gtest.h>

#include "slam/io/csv.h"

namespace regolith::slam::io {
namespace {

TEST(Csv, NonFiniteNumbersAreRejectedWithFileAndLine) {
  CsvRow row;
  row.line = 7;
  row.fields = {"1.5", "nan", "inf", "x"};
  EXPECT_DOUBLE_EQ(CsvDouble("imu.csv", row, 0), 1.5);
  for (size_t column : {1, 2, 3}) {
    try {
      CsvDouble("imu.csv", row, column);
      FAIL() << "column " << column << " must throw";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("imu.csv:7"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace regolith::slam::io
