// hunt.json, samples.csv, boundary.csv, hunt.md and the shrunk failures' folders.
#include "scenarios/hunt_report.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "scenarios/scenario_keys.h"
#include "scenarios/text_file.h"

namespace regolith::scenarios {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string Fixed(double v, int digits = 4) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string Short(double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

std::string KindsOf(const PointVerdict& v) {
  std::string text;
  for (const auto& [strategy, kind] : v.failures)
    text += (text.empty() ? "" : ";") + (strategy.empty() ? "" : strategy + ":") + FailureKindName(kind);
  return text;
}

const PointVerdict& VerdictOf(const HuntResult& r, const std::string& point) {
  for (size_t i = 0; i < r.points.size(); ++i)
    if (r.points[i].name == point) return r.verdicts[i];
  throw std::logic_error("hunt: no point " + point);
}

std::string ValuesText(const HuntSpec& spec, const std::vector<double>& values) {
  std::string text;
  for (size_t k = 0; k < spec.keys.size(); ++k)
    text += (k ? ", " : "") + spec.keys[k].key.substr(spec.keys[k].key.rfind('.') + 1) + " " + Short(values[k]);
  return text;
}

void CopyEvidence(const std::string& from, const std::string& to) {
  std::error_code ec;
  for (const char* file : {"report.json", "report.md", "log.txt"})
    if (fs::exists(fs::path(from) / file)) fs::copy_file(fs::path(from) / file, fs::path(to) / file,
                                                          fs::copy_options::overwrite_existing, ec);
  if (fs::is_directory(fs::path(from) / "failures")) {
    fs::remove_all(fs::path(to) / "failures", ec);
    fs::copy(fs::path(from) / "failures", fs::path(to) / "failures", fs::copy_options::recursive, ec);
  }
  if (ec) throw std::runtime_error("cannot copy the evidence of " + from + " to " + to + ": " + ec.message());
}

Json ResultJson(const HuntSpec& spec, const HuntResult& result) {
  Json j = {{"name", spec.name}, {"file", spec.file}, {"base", spec.base}, {"quick", spec.quick},
            {"strategies", spec.strategies}, {"seed", spec.seed}};
  for (const HuntKey& k : spec.keys) j["keys"].push_back({{"key", k.key}, {"min", k.min}, {"max", k.max}, {"base", k.base}});
  for (size_t i = 0; i < result.points.size(); ++i) {
    const PointVerdict& v = result.verdicts[i];
    Json p = {{"name", result.points[i].name}, {"phase", result.points[i].phase}, {"values", result.points[i].values},
              {"failed", v.failed()}, {"failures", KindsOf(v)}, {"crashed", v.crashed}};
    for (const StrategyOutcome& o : v.strategies)
      p["strategies"][o.strategy] = {{"should_match", o.should_match}, {"recalled", o.recalled}, {"recall", o.recall},
                                     {"false_constraints", o.false_constraints}, {"missed", o.missed},
                                     {"false", o.false_pairs}};
    j["points"].push_back(p);
  }
  j["failures"] = Json::array();
  for (const ShrunkFailure& f : result.failures)
    j["failures"].push_back({{"id", f.id}, {"origin", f.origin}, {"strategy", f.strategy},
                             {"kind", FailureKindName(f.kind)}, {"values", f.values}, {"final_point", f.final_point},
                             {"evaluations", f.evaluations}, {"duplicate_of", f.duplicate_of},
                             {"reason", VerdictOf(result, f.final_point).Reason(f.strategy, f.kind)}});
  return j;
}

std::string SamplesCsv(const HuntSpec& spec, const HuntResult& result) {
  std::ostringstream csv;
  csv << "point,phase";
  for (const HuntKey& k : spec.keys) csv << "," << k.key;
  csv << ",strategy,status,should_match,recalled,recall,false_constraints,failures\n";
  for (size_t i = 0; i < result.points.size(); ++i) {
    const PointVerdict& v = result.verdicts[i];
    for (const std::string& s : spec.strategies) {
      csv << result.points[i].name << "," << result.points[i].phase;
      for (double x : result.points[i].values) csv << "," << KeyNumber(x);
      const StrategyOutcome* o = nullptr;
      for (const StrategyOutcome& c : v.strategies) o = c.strategy == s ? &c : o;
      csv << "," << s << "," << (v.crashed ? "crash" : "ok");
      if (o && o->should_match > 0) csv << "," << o->should_match << "," << o->recalled << "," << Fixed(o->recall);
      else csv << "," << (o ? o->should_match : 0) << ",,";
      csv << "," << (o ? o->false_constraints : 0) << "," << KindsOf(v) << "\n";
    }
  }
  return csv.str();
}

}  // namespace

std::vector<BoundaryRow> HuntBoundaries(const HuntSpec& spec, const HuntResult& result) {
  std::vector<BoundaryRow> rows;
  for (size_t k = 0; k < spec.keys.size(); ++k) {
    if (spec.keys[k].kind == HuntKey::Kind::kCategorical) continue;
    for (const std::string& s : spec.strategies) {
      std::vector<std::pair<double, double>> samples;
      for (size_t i = 0; i < result.points.size(); ++i)
        for (const StrategyOutcome& o : result.verdicts[i].strategies)
          if (o.strategy == s && o.should_match > 0) samples.push_back({result.points[i].values[k], o.recall});
      rows.push_back({spec.keys[k].key, s, EstimateBoundary(samples, 0.5)});
    }
  }
  return rows;
}

std::string ShrunkScenarioYaml(const HuntSpec& spec, const HuntResult& result, const ShrunkFailure& f,
                               int max_skipped_frames) {
  const PointVerdict& v = VerdictOf(result, f.final_point);
  const std::string strategy = f.strategy.empty() ? spec.strategies.front() : f.strategy;
  std::ostringstream head;
  head << "# regolith hunt " << spec.name << " (" << spec.file << "), failure " << f.id << ": point " << f.origin
       << " shrunk toward the base in " << f.evaluations << " runs\n";
  head << "# fails: " << v.Reason(f.strategy, f.kind) << "\n";
  head << "# the key changes that matter (base -> this scenario):\n";
  for (int k : f.changed)
    head << "#   " << spec.keys[size_t(k)].key << ": " << KeyNumber(spec.keys[size_t(k)].base) << " -> "
         << KeyNumber(f.values[size_t(k)]) << "\n";
  if (f.changed.empty()) head << "#   none: the base scenario itself fails this way\n";
  std::string reset;
  for (size_t k = 0; k < spec.keys.size(); ++k)
    if (f.values[k] == spec.keys[k].base) reset += (reset.empty() ? "" : ", ") + spec.keys[k].key;
  if (!reset.empty()) head << "# at the base value (a change there is not needed): " << reset << "\n";
  head << "# `regolith run THIS_FILE --out OUT` exits "
       << (f.kind == FailureKind::kCrash ? "non-zero (the run crashed or timed out)" : "2: expect: states the failing property")
       << "\n";
  const YAML::Node expect = FailureExpect(strategy, f.kind, max_skipped_frames);
  return head.str() + HuntPointYaml(spec, f.values, f.id, expect.IsDefined() ? &expect : nullptr);
}

void WriteHuntResults(const HuntSpec& spec, const HuntResult& result, const std::string& out, int max_skipped_frames) {
  WriteTextFile(out + "/hunt.json", ResultJson(spec, result).dump(1) + "\n");
  WriteTextFile(out + "/samples.csv", SamplesCsv(spec, result));
  std::ostringstream csv;
  csv << "key,strategy,status,boundary,lo,hi,samples,misclassified,recall_falls_with_value\n";
  for (const BoundaryRow& r : HuntBoundaries(spec, result)) {
    const BoundaryEstimate& e = r.estimate;
    csv << r.key << "," << r.strategy << "," << BoundaryStatusName(e.status) << "," << KeyNumber(e.value) << ","
        << KeyNumber(e.lo) << "," << KeyNumber(e.hi) << "," << e.samples << "," << e.misclassified << ","
        << (e.falls_with_value ? "true" : "false") << "\n";
  }
  WriteTextFile(out + "/boundary.csv", csv.str());
  for (const ShrunkFailure& f : result.failures) {
    if (!f.duplicate_of.empty()) continue;
    const std::string dir = out + "/failures/" + f.id;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
    WriteTextFile(dir + "/scenario.yaml", ShrunkScenarioYaml(spec, result, f, max_skipped_frames));
    CopyEvidence(out + "/points/" + f.final_point, dir);
  }
}

void WriteHuntMarkdown(const HuntSpec& spec, const HuntResult& result, const std::string& out, int budget) {
  std::ostringstream md;
  int failing = 0, shrink = 0;
  for (size_t i = 0; i < result.points.size(); ++i) {
    failing += result.verdicts[i].failed() && result.points[i].phase != "shrink" ? 1 : 0;
    shrink += result.points[i].phase == "shrink" ? 1 : 0;
  }
  md << "# Hunt " << spec.name << "\n\n`" << spec.file << "` on `" << spec.base << "`" << (spec.quick ? " (quick form)" : "")
     << ", strategies under test: " << spec.StrategyList() << ", sampler seed " << spec.seed << ".\n\n"
     << "Budget " << budget << ": " << result.points.size() - size_t(shrink) << " points sampled (" << failing
     << " failing), " << shrink << " more runs to shrink " << result.failures.size() << " failures.\n\n";
  md << "| key | min | max | base |\n|---|---|---|---|\n";
  for (const HuntKey& k : spec.keys)
    md << "| `" << k.key << "` | " << KeyNumber(k.min) << " | " << KeyNumber(k.max) << " | " << KeyNumber(k.base) << " |\n";
  md << "\n## Boundary: where recall falls below 0.5\n\nPer key over every point (the other keys vary too); "
        "the interval spans every least-misclassifying step position to the nearest samples.\n\n"
        "| key | strategy | boundary | interval | samples | misclassified |\n|---|---|---|---|---|---|\n";
  for (const BoundaryRow& r : HuntBoundaries(spec, result)) {
    const BoundaryEstimate& e = r.estimate;
    md << "| `" << r.key << "` | " << r.strategy << " | ";
    if (e.status == BoundaryEstimate::Status::kFound)
      md << Short(e.value) << " ± " << Short(0.5 * (e.hi - e.lo)) << (e.falls_with_value ? "" : " (falls as it shrinks)");
    else md << BoundaryStatusName(e.status);
    md << " | " << Short(e.lo) << " – " << Short(e.hi) << " | " << e.samples << " | " << e.misclassified << " |\n";
  }
  md << "\n";
  for (const HuntKey& k : spec.keys) {
    const std::string png = "boundary_" + k.key.substr(k.key.rfind('.') + 1) + ".png";
    if (fs::exists(fs::path(out) / png)) md << "![" << k.key << "](" << png << ")\n";
  }
  md << "\n## Shrunk failures\n\n| id | from | fails | changes that matter | runs | scenario |\n|---|---|---|---|---|---|\n";
  for (const ShrunkFailure& f : result.failures) {
    std::string changes;
    for (int k : f.changed)
      changes += (changes.empty() ? "" : ", ") + spec.keys[size_t(k)].key + " " + Short(f.values[size_t(k)]);
    md << "| " << f.id << " | " << f.origin << " | " << VerdictOf(result, f.final_point).Reason(f.strategy, f.kind)
       << " | " << (changes.empty() ? "none" : changes) << " | " << f.evaluations << " | "
       << (f.duplicate_of.empty() ? "[scenario.yaml](failures/" + f.id + "/scenario.yaml)" : "same as " + f.duplicate_of)
       << " |\n";
  }
  md << "\n## Points\n\n| point | phase | values | failures | evidence |\n|---|---|---|---|---|\n";
  for (size_t i = 0; i < result.points.size(); ++i) {
    const std::string dir = "points/" + result.points[i].name;
    md << "| " << result.points[i].name << " | " << result.points[i].phase << " | "
       << ValuesText(spec, result.points[i].values) << " | " << KindsOf(result.verdicts[i]) << " | [report](" << dir
       << "/report.md)" << (result.verdicts[i].failed() ? ", [failures](" + dir + "/failures/index.md)" : "") << " |\n";
  }
  WriteTextFile(out + "/hunt.md", md.str());
}

}  // namespace regolith::scenarios
