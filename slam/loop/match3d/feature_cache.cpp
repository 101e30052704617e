#include "slam/loop/match3d/feature_cache.h"

#include <sstream>
#include <stdexcept>

namespace regolith::slam {
namespace {

// Writes every visited field as name=value; (a fingerprint of the settings).
class Fingerprint {
 public:
  template <class T>
  void Num(const char* name, T& value, const char*, const config::Bound&, const char*) {
    os_ << name << '=' << value << ';';
  }
  void Angle(const char* name, double& rad, const config::Bound&, const char*) { os_ << name << '=' << rad << ';'; }
  void Flag(const char* name, bool& value, const char*) { os_ << name << '=' << value << ';'; }
  void Choice(const char* name, std::string& value, const std::vector<std::string>&, const char*) {
    os_ << name << '=' << value << ';';
  }
  template <class Nested>
  void Sub(const char* name, Nested& nested) {
    os_ << name << '{';
    nested.VisitFields(*this);
    os_ << '}';
  }
  std::string str() const { return os_.str(); }
  std::ostringstream& os() { return os_; }

 private:
  std::ostringstream os_;
};

// The settings ComputeSubmapFeatures depends on.
std::string FeatureSettings(const Match3dConfig& config) {
  Fingerprint f;
  f.os().precision(17);
  f.Sub("features", const_cast<Match3dFeatureConfig&>(config.features));
  double voxel = config.icp_voxel_m;
  int seed = config.seed;
  f.Num("icp_voxel_m", voxel, "", {}, "");
  f.Num("seed", seed, "", {}, "");
  return f.str();
}

}  // namespace

SubmapFeaturesPtr Match3dFeatureCache::Get(const Submap& submap, const Match3dConfig& config) {
  const std::string settings = FeatureSettings(config);
  if (settings_.empty()) settings_ = settings;
  if (settings != settings_) {
    throw std::logic_error("Match3dFeatureCache: shared by matchers with different feature settings (" + settings_ +
                           " vs " + settings + ")");
  }
  const size_t points = submap.cloud ? submap.cloud->size() : 0;
  auto it = entries_.find(submap.id);
  if (it != entries_.end() && it->second.first_t_ns == submap.first_t_ns &&
      it->second.last_t_ns == submap.last_t_ns && it->second.features->input_points == points) {
    return it->second.features;
  }
  const Cloud empty;
  Entry entry{submap.first_t_ns, submap.last_t_ns,
              ComputeSubmapFeatures(submap.id, submap.cloud ? *submap.cloud : empty, config,
                                    submap.T_world_submap.linear())};
  ++computed_;
  entries_[submap.id] = entry;
  return entry.features;
}

SubmapFeaturesPtr Match3dFeatureCache::Find(int id) const {
  auto it = entries_.find(id);
  return it == entries_.end() ? nullptr : it->second.features;
}

}  // namespace regolith::slam
