// The tracker inputs: tracker:PORT against the simulator (calibrated poses while streaming,
// an invalid sample with the driver's message while lost, bad specs) and opentrack:PORT
// against datagrams sent from the test.
#include <gtest/gtest.h>

#include <thread>

#include "core/errors.hpp"
#include "render/stereo_view.hpp"
#include "task/input_tracker.hpp"
#include "tracker/opentrack.hpp"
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

TEST(TrackerInput, AReconnectionEasesFromWhereTheVesselStoodToTheHand) {
  const DevicePose pose{{25, 2, 0}, {0, 0, 0}};
  ConstantMotion motion(pose);
  FakeIsotrakConfig dc = fast_device();
  dc.motion_file = motion.path();
  FakeIsotrak device(dc);
  task::TrackerInput input(fast_config(device.path()), Calibration{});
  const geometry::Pose current;
  // The first connection places the vessel at once: nothing to ease from.
  ASSERT_TRUE(eventually([&] { return input.sample(0, current).valid; })) << input.device().status().message;
  const geometry::Pose hand = input.sample(0, current).pose;
  EXPECT_NEAR(hand.position.x(), 2.0, 0.01);

  device.set_dead(true);
  ASSERT_TRUE(eventually([&] { return !input.sample(1, current).valid; }));
  device.set_dead(false);
  geometry::Pose stood;  // where the vessel was left, 2 cm left of the hand and lower
  stood.position = hand.position + geometry::Vec3(-2, -3, 0);
  task::InputSample back;
  ASSERT_TRUE(eventually([&] { return (back = input.sample(1, stood)).valid; }));
  EXPECT_TRUE(back.pose.position.isApprox(stood.position)) << back.pose.position.transpose();
  const task::InputSample mid = input.sample(1 + task::kReconnectEaseSeconds / 2, stood);
  EXPECT_NEAR(mid.pose.position.x(), hand.position.x() - 1, 0.02);  // halfway (smoothstep(1/2) = 1/2)
  const task::InputSample end = input.sample(1 + task::kReconnectEaseSeconds, stood);
  EXPECT_NEAR(end.pose.position.x(), hand.position.x(), 1e-9);
  EXPECT_NEAR(end.pose.position.y(), hand.position.y(), 1e-9);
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

namespace {

void send_pose(int port, const OpentrackPose& p) { UdpSender(port).send(p); }

}  // namespace

TEST(TrackerInput, OpentrackThroughItsShippedCalibrationSmoothedOrRaw) {
  const std::string root = POURLAB_SOURCE_ROOT;
  for (const bool raw : {false, true}) {
    const int port = free_udp_port();
    const std::string spec = "opentrack:" + std::to_string(port) + ",bind=127.0.0.1" + (raw ? ",raw" : "");
    auto input = task::make_tracker_input(spec, shipped_calibration_path(root, Device::opentrack), root);
    EXPECT_EQ(input->name(), "opentrack:" + std::to_string(port));
    auto* tracker_input = dynamic_cast<task::TrackerInput*>(input.get());
    ASSERT_NE(tracker_input, nullptr);
    EXPECT_EQ(tracker_input->filtered(), !raw);
    const task::InputSample before = input->sample(0, {});
    EXPECT_FALSE(before.valid);
    EXPECT_NE(before.message.find("opentrack:"), std::string::npos) << before.message;
    // A still cup 2 cm right of opentrack's origin, its top tilted 30 degrees to the right
    // (roll about the forward axis): the same pose every datagram, so smoothing and
    // prediction leave it where it is.
    ASSERT_TRUE(eventually([&] {
      send_pose(port, {2, 0, 0, 0, 0, -30});
      return input->sample(0, {}).valid;
    })) << input->sample(0, {}).message;
    for (int i = 0; i < 5; ++i) send_pose(port, {2, 0, 0, 0, 0, -30});
    std::this_thread::sleep_for(50ms);
    const task::InputSample s = input->sample(0, {});
    EXPECT_NEAR(s.pose.position.x(), 2.0, 1e-9);   // opentrack x -> scene x
    EXPECT_NEAR(s.pose.position.y(), 12.0, 1e-9);  // the shipped scene origin
    EXPECT_NEAR(s.pose.position.z(), 0.0, 1e-9);
    EXPECT_NEAR(s.pose.orientation.theta, -30 * M_PI / 180, 1e-6);  // roll about the forward axis
    EXPECT_NEAR(s.pose.orientation.phi, 0, 1e-6);
    EXPECT_LT(tracker_input->last_latency(), 1.0);
  }
  EXPECT_THROW(task::make_tracker_input("opentrack:0", "", root), InputError);
  EXPECT_THROW(task::make_tracker_input("opentrack:4242,baud=9600", "", root), InputError);
}

// The head-coupled view (docs/rendering.md, "Stereo"): the fake tracker's second station on
// the head, held at rest and then moved; the input's offset in the screen's frame, and the
// view it makes: a point on the screen stays, one behind it follows the head part of the way
// (x = h + (p - h) z / (z + d)), one in front moves the other way.
TEST(TrackerInput, AHeadMovedLeftShiftsTheViewAsTheGeometrySays) {
  FakeIsotrakConfig dc = fast_device();
  dc.stations = 2;
  FakeIsotrak device(dc);
  // Both in the source's working half-space (+x, TrackerConfig::hemisphere): the head sits
  // above and beyond the cup from the source.
  const DevicePose cup{{25, 2, 0}, {0, 0, 0}}, rest{{45, 0, -30}, {0, 0, 0}};
  device.hold(cup, 1);
  device.hold(rest, 2);
  TrackerConfig c = fast_config(device.path());
  c.head_station = 2;
  task::TrackerInput input(c, Calibration{});
  const geometry::Pose current;
  ASSERT_TRUE(eventually([&] { return input.sample(0, current).valid && input.head_offset().has_value(); }))
      << input.device().status().message;
  EXPECT_NEAR(input.sample(0, current).pose.position.x(), 2.0, 0.01) << "the cup is station 1's, not the head's";
  EXPECT_TRUE(input.head_offset()->isZero(1e-6)) << "the first head record is the rest";

  // 10 cm to the trainee's left: the source's y points right.
  device.hold({{45, -10, -30}, {0, 0, 0}}, 2);
  ASSERT_TRUE(eventually([&] { return input.head_offset()->x() < -9.99; }));
  const Eigen::Vector3d offset = *input.head_offset();
  EXPECT_NEAR(offset.x(), -10, 1e-6);
  EXPECT_NEAR(offset.y(), 0, 1e-6);
  EXPECT_NEAR(offset.z(), 0, 1e-6);
  EXPECT_NEAR(input.sample(0, current).pose.position.x(), 2.0, 0.01) << "the cup did not move";

  render::StereoView v;
  v.head = Eigen::Vector3d(0, 0, v.viewing_distance_cm) + offset;
  const render::Camera cam{{0, 0, 60}, {0, 0, 0}, 40};
  const double s = render::stereo_scale(cam, v);
  const render::EyeCamera eye = render::eye_camera(cam, v, render::Eye::centre, 0.5f, 2000.0f);
  for (double d : {0.0, 30.0, -20.0}) {
    const Eigen::Vector4f q = eye.projection * eye.view * Eigen::Vector4f(float(5 * s), 0.0f, float(-d * s), 1.0f);
    const double x = 0.5 * v.screen_width_cm * q.x() / q.w();
    EXPECT_NEAR(x, -10 + (5 + 10) * 60 / (60 + d), 1e-3) << "depth " << d;
  }
}

TEST(TrackerInput, TheHeadsStationMustBeAnotherOne) {
  TrackerConfig c;
  c.port = "/dev/null";
  c.head_station = 1;  // the cup's too
  EXPECT_THROW(validate(c), InputError);
  c.station = 0;  // any: the head's records would be the cup's
  c.head_station = 2;
  EXPECT_THROW(validate(c), InputError);
  EXPECT_THROW(task::make_tracker_input("tracker:/dev/x,head=7", "", POURLAB_SOURCE_ROOT), InputError);
  // tracker:PORT,head=2 with play --head-station 3 is "head=2,head=3": the last won in silence.
  for (const char* twice : {"tracker:/dev/x,head=2,head=3", "tracker:/dev/x,baud=9600,baud=19200"}) {
    try {
      task::make_tracker_input(twice, "", POURLAB_SOURCE_ROOT);
      ADD_FAILURE() << twice << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("is given twice"), std::string::npos) << e.what();
    }
  }
}
