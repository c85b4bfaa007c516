#include "core/frame_pacer.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace pourlab {
namespace {

using Clock = FramePacer::Clock;
using std::chrono::microseconds;
using std::chrono::milliseconds;

TEST(FramePacer, UnpacedNeverWaits) {
  FramePacer pacer(0);
  const auto t = Clock::now();
  EXPECT_EQ(pacer.next(t), t);
  EXPECT_EQ(pacer.next(t + milliseconds(5)), t + milliseconds(5));
}

TEST(FramePacer, TicksAtFixedIntervalsWhateverEachIterationTook) {
  FramePacer pacer(50);  // 20 ms
  const auto t0 = Clock::now();
  EXPECT_EQ(pacer.next(t0), t0 + milliseconds(20));
  // A long iteration (ended 35 ms in) is followed by a short wait: the schedule holds.
  EXPECT_EQ(pacer.next(t0 + milliseconds(35)), t0 + milliseconds(40));
  // A short one waits the rest of its tick.
  EXPECT_EQ(pacer.next(t0 + milliseconds(41)), t0 + milliseconds(60));
}

TEST(FramePacer, AStallDropsTheBacklogInsteadOfBursting) {
  FramePacer pacer(50);
  const auto t0 = Clock::now();
  pacer.next(t0);                                    // deadline 20 ms
  const auto late = t0 + milliseconds(20 + 20 * FramePacer::kMaxLagTicks + 30);
  EXPECT_EQ(pacer.next(late), late);                 // no wait, schedule restarts here
  EXPECT_EQ(pacer.next(late + milliseconds(1)), late + milliseconds(20));
  // Late by less than the limit: caught up, not restarted.
  const auto t1 = late + milliseconds(20 + 20 * (FramePacer::kMaxLagTicks - 1));
  EXPECT_EQ(pacer.next(t1), late + milliseconds(40));
}

TEST(FramePacer, ChangingTheRateRestartsTheSchedule) {
  FramePacer pacer(50);
  const auto t0 = Clock::now();
  pacer.next(t0);
  pacer.set_hz(100);
  EXPECT_DOUBLE_EQ(pacer.hz(), 100);
  const auto t1 = t0 + milliseconds(3);
  EXPECT_EQ(pacer.next(t1), t1 + milliseconds(10));
  pacer.set_hz(-5);  // below zero is unpaced
  EXPECT_EQ(pacer.next(t1), t1);
}

TEST(FramePacer, WaitKeepsALoopToItsRate) {
  // 12 iterations at 120 Hz take at least 11 ticks of 8.33 ms after the first call (the
  // first tick is a full period too, so 12 ticks): >= 91 ms, and a loose upper bound.
  FramePacer pacer(120);
  const auto t0 = Clock::now();
  for (int i = 0; i < 12; ++i) pacer.wait();
  const auto took = Clock::now() - t0;
  EXPECT_GE(took, microseconds(12 * 8333 - 1000));
  EXPECT_LT(took, milliseconds(1000));
}

}  // namespace
}  // namespace pourlab
