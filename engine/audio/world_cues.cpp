// The frame's cues from the liquid world, read-only (audio.hpp): the air column and mouth of
// each open vessel, and the catch and landing rates from the world's cumulative flows.
#include <algorithm>
#include <cmath>

#include "audio/audio.hpp"
#include "core/angles.hpp"

namespace pourlab::audio {

double resonance_hz(double air_column_cm, double mouth_radius_cm) {
  const double length = std::max(0.0, air_column_cm) + kEndCorrection * std::max(0.0, mouth_radius_cm);
  // A column with no length and no mouth has no finite pitch; the top of hearing stands in.
  return length > 0 ? std::min(20000.0, kSpeedOfSound / (4.0 * length)) : 20000.0;
}

namespace {
// cos 60 degrees: a mouth tilted further from up than this pours rather than rings.
constexpr double kOpenCosine = 0.5;
}  // namespace

bool air_column(const liquid::World& world, liquid::VesselId v, double* air_column_cm, double* mouth_radius_cm) {
  const liquid::VesselState st = world.vessel(v);
  const geometry::Mat3 r = geometry::rotation(st.pose.orientation);
  const geometry::Vec3 axis = r.col(1);  // the vessel's up in world axes
  if (axis.y() < kOpenCosine) return false;
  // The mouth: its area by the shoelace formula over the rim polygon (vessel frame, seen from
  // +y), its plane's height as the rim's mean y (the rims of the engine's shapes are level).
  const auto& rim = world.shape(v).rim();
  if (rim.size() < 3) return false;
  double twice_area = 0, rim_y = 0;
  for (std::size_t i = 0; i < rim.size(); ++i) {
    const auto& p = rim[i];
    const auto& q = rim[(i + 1) % rim.size()];
    twice_area += p.z() * q.x() - p.x() * q.z();
    rim_y += p.y();
  }
  rim_y /= static_cast<double>(rim.size());
  const double area = 0.5 * std::abs(twice_area);
  // The surface plane n . (p - C - (0, H, 0)) = 0 meets the axis C + t a at
  // t = n.y H / (n . a); n . a >= cos(60 + a slosh's few degrees) stays well away from 0.
  const geometry::Vec3& n = st.surface_normal;
  const double t = n.y() * st.level / std::max(1e-6, n.dot(axis));
  *air_column_cm = std::max(0.0, rim_y - t);
  *mouth_radius_cm = std::sqrt(area / kPi);
  return true;
}

FrameCues CueReader::read(const liquid::World& world) {
  FrameCues cues;
  const liquid::Ledger ledger = world.ledger();
  const double now = world.time();
  const double dt = now - time_;
  if (!started_) {
    caught_.assign(world.vessel_count(), 0);
    started_ = true;
  }
  caught_.resize(world.vessel_count(), 0);
  // No time passed (a paused frame, the first read): no rates, only the columns.
  const double per_second = dt > 0 ? 1.0 / dt : 0.0;
  for (std::size_t i = 0; i < world.vessel_count(); ++i) {
    const liquid::Quanta caught = i < ledger.vessels.size() ? ledger.vessels[i].caught : 0;
    const double rate = liquid::to_cc(caught - caught_[i]) * per_second;
    caught_[i] = caught;
    VesselCue c;
    c.vessel = static_cast<std::uint32_t>(i);
    if (!air_column(world, world.vessel_id(i), &c.air_column_cm, &c.mouth_radius_cm)) continue;
    c.catch_rate_cc_s = std::max(0.0, rate);
    cues.vessels.push_back(c);
  }
  cues.spill_rate_cc_s = std::max(0.0, liquid::to_cc(ledger.total.spilled - spilled_) * per_second);
  spilled_ = ledger.total.spilled;
  time_ = now;
  return cues;
}

}  // namespace pourlab::audio
