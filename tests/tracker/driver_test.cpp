// The driver against the simulator on a pseudo terminal: both encodings, both modes,
// start-up from every state the device can be left in, every kind of line trouble, the
// watchdog and the reconnection.
#include <gtest/gtest.h>

#include <unistd.h>

#include "core/errors.hpp"
#include "test_support.hpp"
#include "tracker/serial_line.hpp"

using namespace pourlab::tracker;
using namespace pourlab::tracker::testing;
using namespace std::chrono_literals;

namespace {

// Negative values in every field that has a sign, so they run into the previous field.
const DevicePose kPose{{12.5, -3.25, -7.75}, {30.0, -20.0, -45.0}};

void expect_pose(const Record& r, const DevicePose& p, double tol) {
  EXPECT_NEAR(r.position[0], p.position_cm.x(), tol);
  EXPECT_NEAR(r.position[1], p.position_cm.y(), tol);
  EXPECT_NEAR(r.position[2], p.position_cm.z(), tol);
  const Eigen::Quaterniond q = from_euler_deg(p.euler_deg.x(), p.euler_deg.y(), p.euler_deg.z());
  EXPECT_NEAR(std::abs(r.attitude().dot(q)), 1.0, 1e-6);
}

std::vector<Sample> collect(Tracker& t, std::size_t n) {
  std::vector<Sample> all;
  eventually([&] {
    t.take_all(all);
    return all.size() >= n;
  });
  return all;
}

}  // namespace

TEST(Driver, StreamsEachFormatAndConfiguresTheDevice) {
  for (const RecordFormat& f : {quaternion_ascii(), euler_ascii(), quaternion_binary()}) {
    ConstantMotion motion(kPose);
    FakeIsotrakConfig dc = fast_device();
    dc.motion_file = motion.path();
    FakeIsotrak device(dc);
    TrackerConfig c = fast_config(device.path());
    c.format = f;
    Tracker tracker(c);
    const auto samples = collect(tracker, 20);
    ASSERT_GE(samples.size(), 20u) << output_list_command(f) << ": " << tracker.status().message;
    for (const Sample& s : samples) {
      expect_pose(s.record, kPose, f.encoding == Encoding::binary ? 0.003 : 0.0051);
      EXPECT_EQ(s.record.station, 1);
    }
    for (std::size_t i = 1; i < samples.size(); ++i) {
      EXPECT_EQ(samples[i].sequence, samples[i - 1].sequence + 1);
      EXPECT_GE(samples[i].arrival, samples[i - 1].arrival);
    }
    EXPECT_EQ(samples.back().record.has_euler, f.encoding == Encoding::ascii && f.items[1] == 4);
    const FakeIsotrakStats st = device.stats();
    EXPECT_EQ(st.format.encoding, f.encoding);
    EXPECT_EQ(st.format.items, f.items);
    EXPECT_EQ(st.format.units, Units::centimetres);
    EXPECT_TRUE(st.continuous);
    EXPECT_EQ(st.received.substr(0, 2), "cS");  // stop the stream, then ask for status
    EXPECT_NE(st.received.find(output_list_command(f)), std::string::npos);
    EXPECT_EQ(tracker.status().state, LinkState::streaming);
  }
}

TEST(Driver, PolledModeAsksForEachRecord) {
  ConstantMotion motion(kPose);
  FakeIsotrakConfig dc = fast_device();
  dc.motion_file = motion.path();
  FakeIsotrak device(dc);
  TrackerConfig c = fast_config(device.path());
  c.continuous = false;
  c.format = quaternion_binary();
  Tracker tracker(c);
  const auto samples = collect(tracker, 10);
  ASSERT_GE(samples.size(), 10u) << tracker.status().message;
  for (const Sample& s : samples) expect_pose(s.record, kPose, 0.003);
  EXPECT_FALSE(device.stats().continuous);
  EXPECT_GE(device.stats().polls, 10);
}

TEST(Driver, StartsWhileTheDeviceIsStreaming) {
  // The device streams its power-on format (ASCII, inches, Euler) into a line nobody
  // reads; the driver must stop it, flush, and still get its status reply and its format.
  ConstantMotion motion(kPose);
  FakeIsotrakConfig dc = fast_device();
  dc.motion_file = motion.path();
  dc.streaming_at_start = true;
  FakeIsotrak device(dc);
  std::this_thread::sleep_for(200ms);
  ASSERT_GT(device.stats().records, 0);
  TrackerConfig c = fast_config(device.path());
  c.format = quaternion_binary();
  Tracker tracker(c);
  const auto samples = collect(tracker, 10);
  ASSERT_GE(samples.size(), 10u) << tracker.status().message;
  for (const Sample& s : samples) expect_pose(s.record, kPose, 0.003);
  EXPECT_EQ(device.stats().reinits, 0);
}

TEST(Driver, ReinitialisesAWedgedDevice) {
  FakeIsotrakConfig dc = fast_device();
  dc.wedged = true;
  dc.streaming_at_start = true;
  FakeIsotrak device(dc);
  Tracker tracker(fast_config(device.path()));
  ASSERT_GE(collect(tracker, 5).size(), 5u) << tracker.status().message;
  const FakeIsotrakStats st = device.stats();
  EXPECT_EQ(st.reinits, 1);
  EXPECT_NE(st.received.find("\r\x19"), std::string::npos);  // CR, then Ctrl-Y
}

TEST(Driver, NeverYieldsAPoseFromADamagedRecord) {
  // Every kind of damage at once; the pose is constant, so any record that got through
  // with a damaged field would show as a different pose.
  for (const RecordFormat& f : {quaternion_ascii(), euler_ascii(), quaternion_binary()}) {
    ConstantMotion motion(kPose);
    FakeIsotrakConfig dc = fast_device();
    dc.motion_file = motion.path();
    dc.rate_hz = 400;
    dc.noise.garbage = 0.2;
    dc.noise.truncate = 0.2;
    dc.noise.bad_station = 0.2;
    dc.noise.corrupt = 0.2;
    FakeIsotrak device(dc);
    TrackerConfig c = fast_config(device.path());
    c.format = f;
    c.watchdog = 2000ms;
    Tracker tracker(c);
    const auto samples = collect(tracker, 60);
    ASSERT_GE(samples.size(), 60u) << tracker.status().message;
    for (const Sample& s : samples) expect_pose(s.record, kPose, f.encoding == Encoding::binary ? 0.003 : 0.0051);
    EXPECT_GT(tracker.status().rejected, 0u);
    // About 0.2^4 of the records are untouched; far fewer valid ones than sent came out.
    EXPECT_LT(static_cast<long>(tracker.status().records), device.stats().records);
  }
}

TEST(Driver, JitterPassesThroughAsMeasurementNoise) {
  ConstantMotion motion(kPose);
  FakeIsotrakConfig dc = fast_device();
  dc.motion_file = motion.path();
  dc.noise.jitter_cm = 0.5;
  dc.noise.jitter_deg = 0.5;
  FakeIsotrak device(dc);
  Tracker tracker(fast_config(device.path()));
  const auto samples = collect(tracker, 50);
  ASSERT_GE(samples.size(), 50u);
  double spread = 0;
  for (const Sample& s : samples) {
    const double d = (s.record.position_cm() - kPose.position_cm).norm();
    EXPECT_LT(d, 5.0);  // 10 sigma in 3-D
    spread += d;
  }
  EXPECT_GT(spread / static_cast<double>(samples.size()), 0.1);
}

TEST(Driver, SelectsAStation) {
  FakeIsotrakConfig dc = fast_device();
  dc.stations = 2;
  FakeIsotrak device(dc);
  TrackerConfig c = fast_config(device.path());
  c.station = 2;
  Tracker tracker(c);
  const auto samples = collect(tracker, 20);
  ASSERT_GE(samples.size(), 20u);
  for (const Sample& s : samples) EXPECT_EQ(s.record.station, 2);
}

TEST(Driver, LosesADeadLineAndReconnectsWhenItComesBack) {
  FakeIsotrakConfig dc = fast_device();
  dc.dead_after = 40;
  dc.dead_for = 1500ms;
  FakeIsotrak device(dc);
  Tracker tracker(fast_config(device.path()));
  ASSERT_TRUE(eventually([&] { return tracker.status().state == LinkState::streaming; }));
  ASSERT_TRUE(eventually([&] { return tracker.status().state == LinkState::lost; }));
  EXPECT_NE(tracker.status().message.find("lost"), std::string::npos) << tracker.status().message;
  // While lost, the last sample is still there but no new one comes.
  const auto before = tracker.latest();
  ASSERT_TRUE(before.has_value());
  ASSERT_TRUE(eventually([&] { return tracker.status().state == LinkState::streaming; }))
      << tracker.status().message;
  EXPECT_GE(tracker.status().connects, 2);
  ASSERT_TRUE(eventually([&] { return tracker.latest()->sequence > before->sequence; }));
}

TEST(Driver, ReconnectsAfterALineKilledByHand) {
  FakeIsotrak device(fast_device());
  Tracker tracker(fast_config(device.path()));
  ASSERT_TRUE(eventually([&] { return tracker.status().state == LinkState::streaming; }));
  device.set_dead(true);
  ASSERT_TRUE(eventually([&] { return tracker.status().state == LinkState::lost; }));
  device.set_dead(false);
  ASSERT_TRUE(eventually([&] { return tracker.status().state == LinkState::streaming; }));
}

TEST(Driver, WrongBaudIsGarbageAndNeverARecord) {
  FakeIsotrakConfig dc = fast_device();
  dc.streaming_at_start = true;  // the device streams at 19200
  FakeIsotrak device(dc);
  TrackerConfig c = fast_config(device.path());
  c.baud = 9600;
  Tracker tracker(c);
  ASSERT_TRUE(eventually([&] { return tracker.status().bytes > 1000; }));
  EXPECT_TRUE(device.stats().garbled);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(tracker.status().records, 0u);
  EXPECT_FALSE(tracker.latest().has_value());
  EXPECT_NE(tracker.status().state, LinkState::streaming);
}

TEST(Driver, ForcedGarbageBreaksAStreamingTracker) {
  FakeIsotrak device(fast_device());
  Tracker tracker(fast_config(device.path()));
  ASSERT_TRUE(eventually([&] { return tracker.status().state == LinkState::streaming; }));
  device.set_wrong_baud(true);
  ASSERT_TRUE(eventually([&] { return tracker.status().state == LinkState::lost; }));
  const std::uint64_t records = tracker.status().records;
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(tracker.status().records, records);
  device.set_wrong_baud(false);
  ASSERT_TRUE(eventually([&] { return tracker.status().state == LinkState::streaming; }));
}

TEST(Driver, ADeadLineFromTheStartSendsNoByte) {
  FakeIsotrak device(fast_device());
  device.set_dead(true);
  Tracker tracker(fast_config(device.path()));
  ASSERT_TRUE(eventually([&] { return tracker.status().message.find("status") != std::string::npos; }))
      << tracker.status().message;
  EXPECT_TRUE(tracker.status().port_opened);
  EXPECT_EQ(tracker.status().bytes, 0u);
  EXPECT_EQ(tracker.status().records, 0u);
}

TEST(Driver, MissingPortSaysSo) {
  Tracker tracker(fast_config("/dev/pourlab-no-such-port"));
  ASSERT_TRUE(eventually([&] { return tracker.status().message.find("no such port") != std::string::npos; }))
      << tracker.status().message;
  EXPECT_FALSE(tracker.status().port_opened);
}

TEST(Driver, StopsPromptlyEvenDuringALongReinitWait) {
  FakeIsotrakConfig dc = fast_device();
  dc.wedged = true;
  FakeIsotrak device(dc);
  TrackerConfig c = fast_config(device.path());
  c.reinit_wait = 60s;
  auto tracker = std::make_unique<Tracker>(c);
  ASSERT_TRUE(eventually([&] { return device.stats().reinits == 1; }));
  const auto t0 = std::chrono::steady_clock::now();
  tracker.reset();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 10s);  // not 60 s
}

TEST(Driver, RejectsABadConfiguration) {
  TrackerConfig c = fast_config("/dev/ttyUSB0");
  c.baud = 12345;
  EXPECT_THROW(Tracker{c}, pourlab::InputError);
  c = fast_config("");
  EXPECT_THROW(Tracker{c}, pourlab::InputError);
  c = fast_config("/dev/ttyUSB0");
  c.station = 9;
  EXPECT_THROW(Tracker{c}, pourlab::InputError);
}

TEST(SerialLine, ExclusiveOpenMakesASecondOpenBusy) {
  FakeIsotrak device(fast_device());
  SerialLine first({device.path(), 19200, false});
  try {
    SerialLine second({device.path(), 19200, false});
    FAIL() << "a second open succeeded";
  } catch (const SerialError& e) {
    EXPECT_EQ(e.kind(), SerialError::Kind::busy);
    EXPECT_NE(std::string(e.what()).find("busy"), std::string::npos);
  }
}

TEST(SerialLine, ClearErrorsForWhatIsNotAPort) {
  try {
    SerialLine line({"/dev/pourlab-no-such-port", 19200, false});
    FAIL();
  } catch (const SerialError& e) {
    EXPECT_EQ(e.kind(), SerialError::Kind::missing);
    EXPECT_NE(std::string(e.what()).find("/dev/pourlab-no-such-port"), std::string::npos);
  }
  try {
    SerialLine line({"/dev/null", 19200, false});
    FAIL();
  } catch (const SerialError& e) {
    EXPECT_EQ(e.kind(), SerialError::Kind::not_serial);
  }
  try {
    SerialLine line({"/proc/self/status", 19200, false});
    FAIL();
  } catch (const SerialError& e) {
    EXPECT_EQ(e.kind(), SerialError::Kind::not_serial);
  }
}

TEST(SerialLine, AHungUpLineThrows) {
  auto device = std::make_unique<FakeIsotrak>(fast_device());
  SerialLine line({device->path(), 19200, false});
  device.reset();  // closes the master side
  std::uint8_t buffer[16];
  EXPECT_THROW(
      {
        for (int i = 0; i < 100; ++i) line.read_some(buffer, sizeof buffer, 20ms);
      },
      SerialError);
}
