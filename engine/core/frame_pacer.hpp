#pragma once
// One pacing of loops by the wall clock, for the window's frame cap (view::Display, at most
// --max-fps frames per second when the driver gives no vsync) and for a headless session fed
// by a live device (app::run_session, one frame per 1/60 s). Pacing only decides when a loop
// goes on: the simulation is stepped per recorded sample, so a pacer never changes a result.
#include <chrono>

namespace pourlab {

class FramePacer {
 public:
  using Clock = std::chrono::steady_clock;

  /// A loop late by more than this many ticks drops its backlog: after a stall (a slow
  /// frame, a window being dragged) the schedule restarts from now, rather than letting
  /// a burst of unpaced iterations catch up.
  static constexpr int kMaxLagTicks = 3;

  /// At most `hz` iterations per second; 0 (or less) = unpaced, wait() returns at once.
  explicit FramePacer(double hz = 0) { set_hz(hz); }

  /// Changes the rate; the schedule starts again at the next tick.
  void set_hz(double hz);
  double hz() const { return hz_; }

  /// The time the iteration ending at `now` must wait until, advancing the schedule by one
  /// tick (ticks at t0 + k / hz, t0 the first call). Pure but for the schedule: the clock is
  /// given, so tests need no sleeping. Unpaced: `now`.
  Clock::time_point next(Clock::time_point now);

  /// Sleeps until next(Clock::now()).
  void wait();

 private:
  double hz_ = 0;
  Clock::duration period_{};
  Clock::time_point deadline_{};
  bool started_ = false;
};

}  // namespace pourlab
