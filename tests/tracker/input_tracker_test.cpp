// The tracker:PORT input against the simulator: calibrated poses while streaming, an
// invalid sample with the driver's message while lost, and bad specs.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "task/input_tracker.hpp"
#include "test_support.hpp"

using namespace pourlab;
using namespace pourlab::tracker;
using namespace pourlab::tracker::testing;
using namespace std::chrono_literals;

TEST(TrackerInput, GivesCalibratedPosesAndPausesWhileLost) {
  // The cup held level (receiver attitude = the calibration's level), 2 cm to the right
  // of the calibration's origin, and tilted 30 degrees about the source's x axis.
  const DevicePose pose{{25, 2, 0}, {0, 0, 30}};
  ConstantMotion motion(pose);
  FakeIsotrakConfig dc = fast_device();
  dc.motion_file = motion.path();
  FakeIsotrak device(dc);
  TrackerConfig c = fast_config(device.path());
  task::TrackerInput input(c, Calibration{});
  EXPECT_EQ(input.name(), "tracker:" + device.path());
  const geometry::Pose current;
  ASSERT_TRUE(eventually([&] { return input.sample(0, current).valid; })) << input.device().status().message;
  const task::InputSample s = input.sample(0, current);
  EXPECT_NEAR(s.pose.position.x(), 2.0, 0.01);   // tracker y -> scene x
  EXPECT_NEAR(s.pose.position.y(), 12.0, 0.01);  // the calibration's scene origin
  EXPECT_NEAR(s.pose.orientation.theta, -30 * M_PI / 180, 1e-3);  // roll about forward = -z
  EXPECT_NEAR(s.pose.orientation.phi, 0, 1e-3);

  device.set_dead(true);
  ASSERT_TRUE(eventually([&] { return !input.sample(0, current).valid; }));
  geometry::Pose held;
  held.position = {1, 2, 3};
  const task::InputSample lost = input.sample(0, held);
  EXPECT_NE(lost.message.find("lost"), std::string::npos) << lost.message;
  EXPECT_TRUE(lost.pose.position.isApprox(held.position));
  device.set_dead(false);
  ASSERT_TRUE(eventually([&] { return input.sample(0, current).valid; }));
}

TEST(TrackerInput, BadSpecsAreInputErrors) {
  const std::string root = POURLAB_SOURCE_ROOT;
  EXPECT_THROW(task::make_tracker_input("tracker:", "", root), InputError);
  EXPECT_THROW(task::make_tracker_input("tracker:/dev/x,baud=fast", "", root), InputError);
  EXPECT_THROW(task::make_tracker_input("tracker:/dev/x,baud=12345", "", root), InputError);
  EXPECT_THROW(task::make_tracker_input("tracker:/dev/x,parity=odd", "", root), InputError);
  EXPECT_THROW(task::make_tracker_input("tracker:/dev/x", "/nonexistent/cal.json", root), InputError);
  // A good spec with no device behind it is an input that says "lost", not an error.
  auto input = task::make_tracker_input("tracker:/dev/pourlab-no-such-port,format=binary",
                                        shipped_calibration_path(root), root);
  EXPECT_FALSE(input->sample(0, {}).valid);
}
