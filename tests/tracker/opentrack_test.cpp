// opentrack's UDP output as a tracker: the datagram's checks (every refusal counted, never
// applied), the attitude convention, and the listener against datagrams sent from the test
// on localhost -- streaming, refusals, lost after the watchdog, back again, a taken port.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "core/errors.hpp"
#include "test_support.hpp"
#include "tracker/opentrack.hpp"

using namespace pourlab;
using namespace pourlab::tracker;
using namespace pourlab::tracker::testing;
using namespace std::chrono_literals;

namespace {

std::vector<std::uint8_t> bytes_of(const OpentrackPose& p) {
  const auto a = encode_opentrack_packet(p);
  return {a.begin(), a.end()};
}

PacketReject reject_of(const std::vector<std::uint8_t>& b) {
  const auto r = parse_opentrack_packet(b.data(), b.size());
  EXPECT_TRUE(std::holds_alternative<PacketReject>(r));
  return std::holds_alternative<PacketReject>(r) ? std::get<PacketReject>(r) : PacketReject::count_;
}

}  // namespace

TEST(OpentrackPacket, SixLittleEndianDoublesExactly) {
  // 1.0 is 0x3ff0000000000000: its bytes little-endian end in f0 3f, whatever this machine is.
  std::vector<std::uint8_t> b(48, 0);
  b[6] = 0xf0;
  b[7] = 0x3f;                         // x = 1
  b[8 * 5 + 7] = 0xc0;                 // roll = -2 (0xc000000000000000)
  const auto r = parse_opentrack_packet(b.data(), b.size());
  ASSERT_TRUE(std::holds_alternative<OpentrackPose>(r));
  EXPECT_EQ(std::get<OpentrackPose>(r).x, 1.0);
  EXPECT_EQ(std::get<OpentrackPose>(r).roll, -2.0);
  // Encoding and parsing give back the very doubles.
  const OpentrackPose p{12.345678901234567, -0.1, 1e-300, 179.99, -90.5, 0.3};
  const auto back = std::get<OpentrackPose>(parse_opentrack_packet(bytes_of(p).data(), 48));
  EXPECT_EQ(back.x, p.x);
  EXPECT_EQ(back.z, p.z);
  EXPECT_EQ(back.pitch, p.pitch);
}

TEST(OpentrackPacket, RefusesShortLongNotFiniteAndOutOfRange) {
  const auto good = bytes_of({1, 2, 3, 4, 5, 6});
  EXPECT_EQ(reject_of({}), PacketReject::short_packet);
  EXPECT_EQ(reject_of({good.begin(), good.begin() + 47}), PacketReject::short_packet);
  auto longer = good;
  longer.push_back(0);
  EXPECT_EQ(reject_of(longer), PacketReject::long_packet);
  // The true length counts, not what fitted a buffer.
  EXPECT_EQ(std::get<PacketReject>(parse_opentrack_packet(good.data(), 65507)), PacketReject::long_packet);
  for (int field = 0; field < 6; ++field) {
    for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
      double v[6] = {1, 2, 3, 4, 5, 6};
      v[field] = bad;
      EXPECT_EQ(reject_of(bytes_of({v[0], v[1], v[2], v[3], v[4], v[5]})), PacketReject::not_finite) << field;
    }
  }
  EXPECT_EQ(reject_of(bytes_of({1e4 + 1, 0, 0, 0, 0, 0})), PacketReject::out_of_range);
  EXPECT_EQ(reject_of(bytes_of({0, 0, -2e4, 0, 0, 0})), PacketReject::out_of_range);
  EXPECT_EQ(reject_of(bytes_of({0, 0, 0, 180.5, 0, 0})), PacketReject::out_of_range);
  EXPECT_EQ(reject_of(bytes_of({0, 0, 0, 0, 0, -181})), PacketReject::out_of_range);
  EXPECT_TRUE(std::holds_alternative<OpentrackPose>(parse_opentrack_packet(bytes_of({1e4, 0, 0, -180, 180, 180}).data(), 48)));
}

TEST(OpentrackPacket, RandomDatagramsNeverYieldABadPose) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 100);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> b(static_cast<std::size_t>(i % 3 == 0 ? 48 : length(rng)));
    for (auto& x : b) x = static_cast<std::uint8_t>(byte(rng));
    const auto r = parse_opentrack_packet(b.data(), b.size());
    if (const auto* p = std::get_if<OpentrackPose>(&r)) {
      ++accepted;
      ASSERT_EQ(b.size(), 48u);
      for (double v : {p->x, p->y, p->z}) ASSERT_TRUE(std::isfinite(v) && std::abs(v) <= 1e4);
      for (double v : {p->yaw, p->pitch, p->roll}) ASSERT_TRUE(std::isfinite(v) && std::abs(v) <= 180);
    }
  }
  EXPECT_GT(accepted, 0);  // random doubles are mostly tiny or huge: some pass
}

TEST(OpentrackPacket, AttitudeConvention) {
  const Eigen::Vector3d forward(0, 0, -1);
  // A positive pitch lifts the forward axis; a positive yaw turns it to the left (-x); a
  // positive roll turns the right axis (+x) up about the forward axis... towards +y.
  EXPECT_TRUE((from_opentrack_deg(0, 90, 0) * forward).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE((from_opentrack_deg(90, 0, 0) * forward).isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
  EXPECT_TRUE((from_opentrack_deg(0, 0, 90) * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  // Yaw is applied last (outermost): pitch up, then turn left, still looks up.
  EXPECT_NEAR((from_opentrack_deg(90, 45, 0) * forward).y(), std::sqrt(0.5), 1e-12);
  const Record r = to_record({1, 2, 3, 10, 20, 30});
  EXPECT_EQ(r.station, 1);
  EXPECT_EQ(r.position[2], 3.0);
  EXPECT_TRUE(r.attitude().isApprox(from_opentrack_deg(10, 20, 30)));
}

TEST(OpentrackSpec, PortsBindAndMistakes) {
  EXPECT_EQ(opentrack_config_from_spec("opentrack").port, 4242);
  EXPECT_EQ(opentrack_config_from_spec("opentrack:5000").port, 5000);
  EXPECT_EQ(opentrack_config_from_spec("opentrack:5000,bind=127.0.0.1").bind, "127.0.0.1");
  EXPECT_EQ(opentrack_config_from_spec("opentrack,bind=127.0.0.1").port, 4242);
  for (const char* bad : {"opentrack:", "opentrack:0", "opentrack:65536", "opentrack:42x", "opentrack:1,bind=",
                          "opentrack:1,bind=localhost", "opentrack:1,baud=9600", "opentracker:1"})
    EXPECT_THROW(opentrack_config_from_spec(bad), InputError) << bad;
  EXPECT_FALSE(is_opentrack_spec("opentracker"));
  EXPECT_FALSE(is_opentrack_spec("/dev/ttyUSB0"));
}

TEST(OpentrackTracker, StreamsRefusesGoesLostAndComesBack) {
  OpentrackConfig c;
  c.port = free_udp_port();
  c.bind = "127.0.0.1";
  c.watchdog = 300ms;
  c.queue_capacity = 100;
  OpentrackTracker device(c);
  EXPECT_EQ(device.where(), "opentrack:" + std::to_string(c.port));
  ASSERT_TRUE(eventually([&] { return device.status().port_opened; })) << device.status().message;
  EXPECT_FALSE(device.latest());
  EXPECT_EQ(device.state(), LinkState::connecting);
  UdpSender send(c.port);
  send.send(bytes_of({1, 2, 3, 0, 0, 0}));
  ASSERT_TRUE(eventually([&] { return device.state() == LinkState::streaming; })) << device.status().message;
  EXPECT_EQ(device.latest()->record.position[1], 2.0);

  // Refused datagrams, each kind, change nothing but the counts.
  auto longer = bytes_of({9, 9, 9, 0, 0, 0});
  longer.push_back(1);
  send.send(std::vector<std::uint8_t>{1, 2, 3});
  send.send(longer);
  send.send(bytes_of({std::nan(""), 9, 9, 0, 0, 0}));
  send.send(bytes_of({9, 9, 9, 500, 0, 0}));
  ASSERT_TRUE(eventually([&] { return device.stats().datagrams == 5; }));
  const OpentrackStats s = device.stats();
  for (int k = 0; k < static_cast<int>(PacketReject::count_); ++k) EXPECT_EQ(s.rejected[static_cast<std::size_t>(k)], 1u) << k;
  EXPECT_EQ(device.latest()->record.position[1], 2.0);
  EXPECT_EQ(device.status().records, 1u);
  EXPECT_EQ(device.status().rejected, 4u);
  std::vector<Sample> queued;
  EXPECT_EQ(device.take_all(queued), 1u);

  // Nothing valid for the watchdog's time: lost, with a message; the next pose is back.
  ASSERT_TRUE(eventually([&] { return device.state() == LinkState::lost; }));
  EXPECT_NE(device.status().message.find("lost"), std::string::npos) << device.status().message;
  send.send(bytes_of({4, 5, 6, 0, 0, 0}));
  ASSERT_TRUE(eventually([&] { return device.state() == LinkState::streaming; }));
  EXPECT_EQ(device.latest()->record.position[0], 4.0);
  EXPECT_EQ(device.latest()->sequence, 2u);
}

TEST(OpentrackTracker, ATakenPortIsSaidNotThrown) {
  OpentrackConfig c;
  c.port = free_udp_port();
  c.bind = "127.0.0.1";
  OpentrackTracker first(c);
  ASSERT_TRUE(eventually([&] { return first.status().port_opened; }));
  OpentrackTracker second(c);
  ASSERT_TRUE(eventually([&] { return second.status().message.find("cannot listen") != std::string::npos; }))
      << second.status().message;
  EXPECT_FALSE(second.status().port_opened);
  const Silence why = diagnose_silence(c, TrackerStatus{}, second.status(), second.stats(), 3.0);
  EXPECT_EQ(why.kind, "no_port");
}

TEST(OpentrackTracker, SilenceIsToldApart) {
  OpentrackConfig c;
  c.port = free_udp_port();
  c.bind = "127.0.0.1";
  OpentrackTracker device(c);
  ASSERT_TRUE(eventually([&] { return device.status().port_opened; }));
  const TrackerStatus start = device.status();
  EXPECT_EQ(diagnose_silence(c, start, device.status(), device.stats(), 3.0).kind, "dead_line");
  UdpSender send(c.port);
  send.send(std::vector<std::uint8_t>{1, 2, 3, 4});
  ASSERT_TRUE(eventually([&] { return device.stats().datagrams == 1; }));
  const Silence garbage = diagnose_silence(c, start, device.status(), device.stats(), 3.0);
  EXPECT_EQ(garbage.kind, "garbage");
  EXPECT_NE(garbage.message.find("short"), std::string::npos) << garbage.message;
  EXPECT_THROW(OpentrackTracker(OpentrackConfig{0, "0.0.0.0", 2000ms, 500ms, 0}), InputError);
}
