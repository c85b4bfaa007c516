#pragma once
// Touch (issue 18, docs/rendering.md, "Touch"): what a gamepad's rumble motors are told, a
// pure function of the held vessel's flows so it is tested on recorded or made-up streams
// without a gamepad. A caught burst is a short pulse on the high-frequency motor scaled by
// the volume caught since the last pulse; pouring out is a low continuous rumble on the
// low-frequency motor scaled by the outflow. Drawing and feel only: nothing here touches
// the world, so no rumble changes a result or a state hash.
#include <nlohmann/json.hpp>

#include <optional>

#include "liquid/liquid.hpp"

namespace pourlab::app {

/// One rumble command: the two motors' strengths (0..1) for `ms` milliseconds (SDL's
/// SDL_GameControllerRumble takes the same three, strengths as 0..65535).
struct Rumble {
  double low = 0;   // the low-frequency (heavy) motor: the weight of the pour
  double high = 0;  // the high-frequency (light) motor: the tick of a caught burst
  int ms = 0;
};

/// The held vessel's cumulative flows at a frame (the ledger's per-vessel counters).
struct TouchFlow {
  double time = 0;       // the world's time, s
  double caught_cc = 0;  // caught from particles since the start
  double poured_cc = 0;  // poured out at its pour point since the start
};

struct TouchParams {
  double full_pulse_cc = 4.0;      // a burst of this much gives the strongest pulse
  double min_pulse = 0.2;          // the weakest pulse worth feeling
  int pulse_ms = 60;               // a pulse's length
  double pulse_interval_s = 0.15;  // at most one pulse this often: a steady stream ticks
  double full_pour_cc_s = 40;      // the outflow that gives the strongest pour rumble
  double max_pour = 0.35;          // the pour rumble stays low under the pulses
  double min_pour = 0.05;          // below this the pour motor is off
  int pour_ms = 100;               // re-sent each frame; a frame's gap does not drop it
};

/// What was sent over a session: the replay's and play --json's "touch".
struct TouchStats {
  long pulses = 0;
  long commands = 0;        // every command sent (pulses and pour updates)
  double on_seconds = 0;    // the time some motor ran (pulses' lengths, the pour's frames)
  double peak = 0;          // the strongest strength sent, 0..1
};

/// Frame by frame, from the flows: what to send, and what has been sent. Pure: the same
/// stream of flows gives the same commands.
class TouchPlanner {
 public:
  explicit TouchPlanner(TouchParams params = {}) : p_(params) {}
  /// A new session (flows from zero again).
  void start();
  /// The command for this frame, if any: a pulse when a burst is due, else the pour's
  /// rumble while pouring, and one stop command when a pour ends.
  std::optional<Rumble> frame(const TouchFlow& now);
  const TouchStats& stats() const { return stats_; }

 private:
  TouchParams p_;
  TouchStats stats_;
  std::optional<TouchFlow> last_;
  double burst_cc_ = 0;          // caught since the last pulse
  double last_pulse_t_ = -1e9;
  bool pouring_ = false;
};

/// The held vessel's flows now (held < 0 or out of range: zeros at the world's time).
TouchFlow touch_flow(const liquid::World& world, int held);

/// {"pulses", "commands", "on_s", "peak"} for the replay's result.
nlohmann::json touch_json(const TouchStats& stats);

}  // namespace pourlab::app
