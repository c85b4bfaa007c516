#include "core/frame_pacer.hpp"

#include <thread>

namespace pourlab {

void FramePacer::set_hz(double hz) {
  hz_ = hz > 0 ? hz : 0;
  period_ = hz_ > 0 ? std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / hz_))
                    : Clock::duration{};
  started_ = false;
}

FramePacer::Clock::time_point FramePacer::next(Clock::time_point now) {
  if (hz_ <= 0) return now;
  if (!started_) {
    deadline_ = now;
    started_ = true;
  }
  // A fixed schedule, not "now + period": an iteration that ran long is followed by a
  // shorter wait, so the rate holds on average.
  deadline_ += period_;
  if (now > deadline_ + kMaxLagTicks * period_) deadline_ = now;
  return deadline_;
}

void FramePacer::wait() {
  const auto until = next(Clock::now());
  if (until > Clock::now()) std::this_thread::sleep_until(until);
}

}  // namespace pourlab
