// Loop closures of another system against the dataset's frame-overlap ground truth.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "scenarios/evaluate.h"
#include "slam/io/time_stamp.h"

namespace regolith::scenarios {
namespace {

struct OverlapPair {
  int64_t t_i_ns = 0, t_j_ns = 0;
  double overlap = 0.0;
};

std::vector<std::string> Fields(std::string text) {
  std::replace(text.begin(), text.end(), ',', ' ');
  std::istringstream ss(text);
  std::vector<std::string> out;
  for (std::string f; ss >> f;) out.push_back(f);
  return out;
}

int64_t Stamp(const std::string& text, const std::string& where) {
  if (text.find('.') == std::string::npos && text.size() >= 16) return std::stoll(text);
  return slam::io::ParseSecondsText(text, where);
}

std::vector<OverlapPair> ReadOverlap(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw std::runtime_error(path + ": cannot open (the dataset's frame-overlap ground truth)");
  std::vector<OverlapPair> pairs;
  std::string text;
  for (int line = 1; std::getline(is, text); ++line) {
    if (text.empty() || text[0] == '#') continue;
    const auto f = Fields(text);
    if (f.size() < 5) throw std::runtime_error(path + ":" + std::to_string(line) + ": expected 7 columns");
    pairs.push_back({std::stoll(f[2]), std::stoll(f[3]), std::stod(f[4])});
  }
  return pairs;
}

std::vector<std::pair<int64_t, int64_t>> ReadLoops(const std::string& path) {
  std::ifstream is(path);
  if (!is) throw std::runtime_error(path + ": cannot open");
  std::vector<std::pair<int64_t, int64_t>> loops;
  std::string text;
  for (int line = 1; std::getline(is, text); ++line) {
    const auto f = Fields(text);
    if (f.empty() || text[0] == '#' || !(std::isdigit(static_cast<unsigned char>(f[0][0])))) continue;
    const std::string where = path + ":" + std::to_string(line);
    if (f.size() < 2) throw std::runtime_error(where + ": expected 't_a,t_b'");
    loops.push_back({Stamp(f[0], where), Stamp(f[1], where)});
  }
  return loops;
}

bool Near(int64_t a, int64_t b, int64_t tol) { return std::llabs(a - b) <= tol; }

// Same unordered pair of times within tol.
bool SamePair(const std::pair<int64_t, int64_t>& loop, const OverlapPair& p, int64_t tol) {
  return (Near(loop.first, p.t_i_ns, tol) && Near(loop.second, p.t_j_ns, tol)) ||
         (Near(loop.first, p.t_j_ns, tol) && Near(loop.second, p.t_i_ns, tol));
}

}  // namespace

nlohmann::json EvaluateFrameLoops(const std::string& dataset_dir, const std::string& loops_csv,
                                  const EvaluateOptions& options) {
  const std::vector<OverlapPair> truth = ReadOverlap(dataset_dir + "/frame_overlap.csv");
  const std::vector<std::pair<int64_t, int64_t>> loops = ReadLoops(loops_csv);
  const int64_t assoc = std::llround(options.max_time_difference_s * 1e9);
  const int64_t window = std::llround(options.loop_window_s * 1e9);
  int correct = 0;
  for (const auto& loop : loops) {
    correct += std::any_of(truth.begin(), truth.end(), [&](const OverlapPair& p) { return SamePair(loop, p, assoc); });
  }
  int should = 0, recalled = 0;
  for (const auto& p : truth) {
    if (p.overlap <= options.should_match_overlap) continue;
    ++should;
    recalled += std::any_of(loops.begin(), loops.end(), [&](const auto& loop) { return SamePair(loop, p, window); });
  }
  nlohmann::json j;
  j["loops"] = loops.size();
  j["correct"] = correct;
  j["false_constraints"] = static_cast<int>(loops.size()) - correct;
  j["should_match_pairs"] = should;
  j["recalled_pairs"] = recalled;
  j["loop_precision"] = loops.empty() ? 1.0 : double(correct) / loops.size();
  j["loop_recall"] = should == 0 ? 0.0 : double(recalled) / should;
  return j;
}

}  // namespace regolith::scenarios
