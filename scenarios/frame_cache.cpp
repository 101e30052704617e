#include "scenarios/frame_cache.h"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "scenarios/scenario_yaml.h"

namespace regolith::scenarios {
namespace {

constexpr char kMagic[8] = {'R', 'G', 'F', 'R', 'A', 'M', 'E', '1'};

/// Two independent 64-bit FNV-1a style streams over bytes (a 128-bit key).
class KeyHasher {
 public:
  explicit KeyHasher(const FrameKey& start = {}) : hi_(0xcbf29ce484222325ULL ^ start.hi), lo_(0x84222325cbf29ce4ULL ^ start.lo) {}
  void Bytes(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) {
      hi_ = (hi_ ^ p[i]) * 0x100000001b3ULL;
      lo_ = (lo_ ^ p[i]) * 0x00000100000001b3ULL + 0x9e3779b97f4a7c15ULL;
    }
  }
  template <class T>
  void Value(const T& v) { Bytes(&v, sizeof v); }
  FrameKey Key() const { return {hi_, lo_}; }

 private:
  uint64_t hi_, lo_;
};

void HashPose(KeyHasher* h, const Eigen::Isometry3d& T) {
  const Eigen::Matrix4d& m = T.matrix();
  h->Bytes(m.data(), 16 * sizeof(double));
}

struct Header {
  char magic[8];
  int32_t width, height;
  double exposure_s, metered_exposure_s;
};

}  // namespace

std::string FrameKey::Hex() const {
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(hi),
                static_cast<unsigned long long>(lo));
  return buf;
}

FrameKey StreamKey(const Scenario& scenario) {
  Scenario s = scenario;  // what does not reach the images is reset to one value
  s.name = "frames";
  s.source_file.clear();
  s.lighting = {LightingPass{}};
  // The rover's body stands on the path's footprint, and with tracks the whole drive marks the ground.
  if (!s.render.rover.tracks && !s.render.rover.shadow) s.path = sim::PathConfig{};
  s.imu = sim::ImuConfig{};
  s.slam = YAML::Node();
  s.expect = YAML::Node();
  s.max_frames = 0;
  s.max_duration_s = 0.0;
  s.quick = false;
  const std::string yaml = ScenarioToYaml(s);
  KeyHasher h;
  h.Bytes(yaml.data(), yaml.size());
  h.Value(scenario.seed);          // written by ScenarioToYaml too, but the key must not rely on it
  h.Value(scenario.render.seed);   // derived, not a YAML key: the sensor noise and sun jitter seed
  return h.Key();
}

FrameKey FrameKeyOf(const FrameKey& stream, int k, const sim::Lighting& lighting, const sim::StereoExposure& exposure) {
  KeyHasher h(stream);
  h.Value(k);
  h.Value(lighting.sun_azimuth_rad);
  h.Value(lighting.sun_elevation_rad);
  h.Value(lighting.sun_angular_radius_rad);
  h.Value(lighting.sky_ambient);
  HashPose(&h, exposure.T_world_body_left);
  HashPose(&h, exposure.T_world_body_right);
  for (const sim::FrameExposure* e : {&exposure.left, &exposure.right}) {
    h.Value(e->exposure_s);
    const uint64_t poses = e->T_world_body_during.size();
    h.Value(poses);
    for (const Eigen::Isometry3d& T : e->T_world_body_during) HashPose(&h, T);
  }
  return h.Key();
}

FrameCache::FrameCache(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_))
    throw std::runtime_error(dir_ + ": cannot create the frame cache folder (" + ec.message() + ")");
}

std::string FrameCache::PathOf(const FrameKey& key) const {
  const std::string hex = key.Hex();
  return dir_ + "/" + hex.substr(0, 2) + "/" + hex + ".frame";
}

std::optional<CachedFrame> FrameCache::Load(const FrameKey& key) const {
  std::ifstream in(PathOf(key), std::ios::binary);
  if (!in) return std::nullopt;
  Header h{};
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (!in || std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.width <= 0 || h.height <= 0 ||
      h.width > 65535 || h.height > 65535)
    return std::nullopt;
  CachedFrame f;
  f.exposure_s = h.exposure_s;
  f.metered_exposure_s = h.metered_exposure_s;
  f.left.create(h.height, h.width, CV_8UC1);
  f.right.create(h.height, h.width, CV_8UC1);
  const std::streamsize bytes = static_cast<std::streamsize>(h.width) * h.height;
  in.read(reinterpret_cast<char*>(f.left.data), bytes);
  in.read(reinterpret_cast<char*>(f.right.data), bytes);
  if (!in || in.peek() != std::char_traits<char>::eof()) return std::nullopt;  // torn or foreign
  return f;
}

void FrameCache::Store(const FrameKey& key, const sim::StereoPair& pair) const {
  const cv::Mat& l = pair.left.image;
  const cv::Mat& r = pair.right.image;
  if (l.type() != CV_8UC1 || r.type() != CV_8UC1 || l.size() != r.size() || !l.isContinuous() || !r.isContinuous())
    throw std::invalid_argument("FrameCache::Store: the pair must be two continuous CV_8UC1 images of one size");
  const std::string path = PathOf(key);
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.width = l.cols;
    h.height = l.rows;
    h.exposure_s = pair.exposure_s;
    h.metered_exposure_s = pair.metered_exposure_s;
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(reinterpret_cast<const char*>(l.data), static_cast<std::streamsize>(l.total()));
    out.write(reinterpret_cast<const char*>(r.data), static_cast<std::streamsize>(r.total()));
    out.close();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(tmp + ": cannot write the cached frame");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot store the cached frame (" + ec.message() + ")");
  }
}

}  // namespace regolith::scenarios
