// Touch: the rumble a gamepad is told, from the held vessel's flows (touch_plan.hpp).
#include "app/touch_plan.hpp"

#include <algorithm>
#include <cmath>

namespace pourlab::app {

void TouchPlanner::start() {
  last_.reset();
  burst_cc_ = 0;
  last_pulse_t_ = -1e9;
  pouring_ = false;
}

std::optional<Rumble> TouchPlanner::frame(const TouchFlow& now) {
  if (!last_ || now.time < last_->time) {  // the first frame, or a session started again
    last_ = now;
    return std::nullopt;
  }
  const double dt = now.time - last_->time;
  const double caught = std::max(0.0, now.caught_cc - last_->caught_cc);
  const double poured = std::max(0.0, now.poured_cc - last_->poured_cc);
  last_ = now;
  if (!(dt > 0)) return std::nullopt;  // a paused frame: nothing flowed, nothing changes

  std::optional<Rumble> out;
  burst_cc_ += caught;
  // A pulse for what was caught since the last one, at most every pulse_interval_s: a drop
  // ticks at once, a steady stream ticks at the interval, each tick as strong as the
  // volume it stands for (and at least the weakest that can be felt).
  // (A microsecond's slack: frame times summed in floating point land a hair either side.)
  if (burst_cc_ > 0 && now.time - last_pulse_t_ >= p_.pulse_interval_s - 1e-6) {
    Rumble r;
    r.high = std::clamp(burst_cc_ / p_.full_pulse_cc, p_.min_pulse, 1.0);
    r.ms = p_.pulse_ms;
    burst_cc_ = 0;
    last_pulse_t_ = now.time;
    ++stats_.pulses;
    stats_.on_seconds += r.ms / 1000.0;
    out = r;
  }
  // The pour: low and steady, in proportion to the outflow; one stop when it ends.
  const double pour = std::min(p_.max_pour, p_.max_pour * (poured / dt) / p_.full_pour_cc_s);
  if (pour >= p_.min_pour) {
    if (!out) out = Rumble{};
    out->low = pour;
    out->ms = std::max(out->ms, p_.pour_ms);
    if (out->high == 0) stats_.on_seconds += dt;  // a pulse this frame already counted its time
    pouring_ = true;
  } else if (pouring_) {
    pouring_ = false;
    if (!out) out = Rumble{};  // all zero: the motors stop
  }
  if (out) {
    ++stats_.commands;
    stats_.peak = std::max({stats_.peak, out->low, out->high});
  }
  return out;
}

TouchFlow touch_flow(const liquid::World& world, int held) {
  TouchFlow f;
  f.time = world.time();
  if (held < 0 || static_cast<std::size_t>(held) >= world.vessel_count()) return f;
  const liquid::Ledger ledger = world.ledger();
  if (static_cast<std::size_t>(held) >= ledger.vessels.size()) return f;
  f.caught_cc = liquid::to_cc(ledger.vessels[static_cast<std::size_t>(held)].caught);
  f.poured_cc = liquid::to_cc(ledger.vessels[static_cast<std::size_t>(held)].poured_out);
  return f;
}

nlohmann::json touch_json(const TouchStats& s) {
  // Seconds to the millisecond, a strength to three places: a summary, not a measurement.
  return {{"pulses", s.pulses},
          {"commands", s.commands},
          {"on_s", std::round(s.on_seconds * 1000.0) / 1000.0},
          {"peak", std::round(s.peak * 1000.0) / 1000.0}};
}

}  // namespace pourlab::app
