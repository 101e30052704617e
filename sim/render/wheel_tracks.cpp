#include "sim/render/wheel_tracks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace regolith::sim {

WheelTracks::WheelTracks(std::vector<TrackSegment> segments, float width_m) : width_m_(width_m) {
  for (const TrackSegment& s : segments) {
    const Eigen::Vector2f ab = s.b - s.a;
    const float len = ab.norm();
    if (ab.squaredNorm() > 1e-8f) chords_.push_back({s, ab / len, len});
  }
  const float r = 0.5f * width_m_;
  for (uint32_t i = 0; i < chords_.size(); ++i) {
    const TrackSegment& s = chords_[i].s;
    const Eigen::Vector2f lo = s.a.cwiseMin(s.b).array() - r, hi = s.a.cwiseMax(s.b).array() + r;
    const int64_t x0 = static_cast<int64_t>(std::floor(lo.x() / kCell)), x1 = static_cast<int64_t>(std::floor(hi.x() / kCell));
    const int64_t y0 = static_cast<int64_t>(std::floor(lo.y() / kCell)), y1 = static_cast<int64_t>(std::floor(hi.y() / kCell));
    for (int64_t ix = x0; ix <= x1; ++ix)
      for (int64_t iy = y0; iy <= y1; ++iy) cells_[Key(ix, iy)].push_back(i);
  }
}

bool WheelTracks::At(float x, float y, float now_s, TrackPoint* point) const {
  const auto it = cells_.find(Key(static_cast<int64_t>(std::floor(x / kCell)), static_cast<int64_t>(std::floor(y / kCell))));
  if (it == cells_.end()) return false;
  const Eigen::Vector2f p(x, y);
  const float r = 0.5f * width_m_;
  // A point belongs to the segment whose strip holds its foot point (the wheel was over it then);
  // only where no strip holds it (the outside of a bend, the ends) to a segment's round end.
  bool found = false, in_strip = false;
  float best_t = std::numeric_limits<float>::infinity();
  for (const uint32_t i : it->second) {
    const TrackSegment& s = chords_[i].s;
    if (!(s.t_s < now_s)) continue;
    const Eigen::Vector2f& dir = chords_[i].dir;
    const float len = chords_[i].len;
    const float u_raw = (p - s.a).dot(dir), u = std::clamp(u_raw, 0.0f, len);
    const float t = s.t_s + (u / len) * (s.t_end_s - s.t_s);  // when the wheel was at the foot point
    const bool strip = u_raw == u;
    if (!(t < now_s) || (in_strip && !strip) || (strip == in_strip && t >= best_t)) continue;
    const Eigen::Vector2f d = p - (s.a + u * dir);
    if (d.squaredNorm() > r * r) continue;
    found = true;
    in_strip = strip;
    best_t = t;
    point->t_s = t;
    point->lateral_m = dir.x() * d.y() - dir.y() * d.x();  // + left of the direction of travel
    point->along_m = s.s_m + u;
    point->dir = dir;
  }
  return found;
}

std::vector<TrackSegment> SimplifyTrack(const std::vector<TrackSample>& samples, float tolerance_m, float max_length_m) {
  std::vector<TrackSegment> out;
  float s_m = 0.0f;
  size_t i = 0;
  while (i + 1 < samples.size()) {
    // Extend the chord from sample i to j while every sample between stays within tolerance.
    size_t j = i + 1;
    for (size_t next = i + 2; next < samples.size(); ++next) {
      const Eigen::Vector2f a = samples[i].xy, b = samples[next].xy;
      const float len = (b - a).norm();
      if (len > max_length_m) break;
      bool straight = len > 0.0f;
      for (size_t k = i + 1; straight && k < next; ++k) {
        const Eigen::Vector2f ap = samples[k].xy - a;
        straight = std::abs((b - a).x() * ap.y() - (b - a).y() * ap.x()) / len <= tolerance_m;
      }
      if (!straight) break;
      j = next;
    }
    const TrackSample& a = samples[i];
    const TrackSample& b = samples[j];
    out.push_back({a.xy, b.xy, a.t_s, b.t_s, s_m});
    s_m += (b.xy - a.xy).norm();
    i = j;
  }
  return out;
}

std::shared_ptr<const WheelTracks> TracksOfWheels(const std::vector<std::vector<TrackSample>>& wheels, float width_m) {
  std::vector<TrackSegment> segments;
  for (const std::vector<TrackSample>& wheel : wheels) {
    const std::vector<TrackSegment> chords = SimplifyTrack(wheel);
    segments.insert(segments.end(), chords.begin(), chords.end());
  }
  return std::make_shared<const WheelTracks>(std::move(segments), width_m);
}

Eigen::Vector2f TrackSlope(const TrackShape& shape, float width_m, const TrackPoint& p, float footprint_m) {
  const Eigen::Vector2f left(-p.dir.y(), p.dir.x());
  Eigen::Vector2f g = Eigen::Vector2f::Zero();
  // Across: the rims rise from the bottom (|lateral| <= w/2 - rim) to the surface at w/2.
  const float inner = 0.5f * width_m - shape.rim_m;
  if (shape.rim_m > 0.0f && std::abs(p.lateral_m) > inner)
    g += (p.lateral_m > 0.0f ? 1.0f : -1.0f) * (shape.depth_m / shape.rim_m) * left;
  // Along: grouser ridges h = g/2 (1 + cos 2πs/λ), faded where the footprint cannot resolve them.
  const float lambda = shape.grouser_spacing_m;
  if (shape.grouser_m > 0.0f && lambda > 0.0f) {
    const float fade = std::clamp(1.0f - footprint_m / (0.25f * lambda), 0.0f, 1.0f);
    const float k = 2.0f * static_cast<float>(M_PI) / lambda;
    g += fade * (-0.5f * shape.grouser_m * k * std::sin(k * p.along_m)) * p.dir;
  }
  return g;
}

}  // namespace regolith::sim
