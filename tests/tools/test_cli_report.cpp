// `regolith evaluate` writes report.md for people: its drift and tilt rows show the numbers of
// report.json, and "n/a" where a metric had nothing to measure (a path shorter than 10 m).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

std::string Dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("regolith_cli_report_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

/// A straight drive along x of `length_m`, 0.5 m per pose; the estimate stretches it by `scale`.
void WriteDrive(const std::string& dir, double length_m, double scale) {
  std::ofstream gt(dir + "/groundtruth.tum"), est(dir + "/est.tum");
  gt << std::setprecision(12);
  est << std::setprecision(12);
  for (int i = 0; i * 0.5 <= length_m; ++i) {
    const double t = 1700000000.0 + i, x = 0.5 * i;
    gt << t << ' ' << x << " 0 0 0 0 0 1\n";
    est << t << ' ' << scale * x << " 0 0 0 0 0 1\n";
  }
}

std::string Row(const std::string& md, const std::string& label) {
  std::istringstream in(md);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| " + label, 0) == 0) return line;
  return "";
}

std::string Evaluate(const std::string& dir) {
  const std::string command = std::string(REGOLITH_CLI) + " evaluate " + dir + " --trajectory " + dir +
                              "/est.tum --out " + dir + "/out > " + dir + "/log.txt 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream md(dir + "/out/report.md");
  return std::string(std::istreambuf_iterator<char>(md), {});
}

TEST(EvaluateReport, DriftAndTiltRowsShowTheJsonValues) {
  const std::string dir = Dir("drift");
  WriteDrive(dir, 20.0, 1.01);
  const std::string md = Evaluate(dir);
  std::ifstream json_file(dir + "/out/report.json");
  const nlohmann::json r = nlohmann::json::parse(json_file);
  const double drift = r["drift_10m"]["translation_percent"].get<double>();
  EXPECT_NEAR(drift, 1.0, 0.05) << "a 1 % stretch is 1 % of drift";
  const std::string row = Row(md, "drift over 10 m");
  ASSERT_FALSE(row.empty()) << md;
  const size_t first = row.find('|', 2) + 1;
  EXPECT_NEAR(std::stod(row.substr(first)), drift, 1e-4) << row;
  EXPECT_NE(Row(md, "roll/pitch RMSE").find("| 0 |"), std::string::npos) << md;
}

TEST(EvaluateReport, AShortPathHasNoDriftAndSaysSo) {
  const std::string dir = Dir("short");
  WriteDrive(dir, 6.0, 1.01);
  const std::string md = Evaluate(dir);
  EXPECT_NE(Row(md, "drift over 10 m").find("n/a / n/a"), std::string::npos) << md;
}

}  // namespace
