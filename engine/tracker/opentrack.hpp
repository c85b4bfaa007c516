#pragma once
// opentrack's "UDP over network" output as a tracker. opentrack (the free tracking hub) turns
// webcams (point, AprilTag and face trackers), phones, Wii remotes and many other devices
// into one pose stream; its UDP output sends one datagram per pose: six little-endian IEEE
// 754 doubles, x, y, z in cm and yaw, pitch, roll in degrees, 48 bytes and nothing else.
// OpentrackTracker listens on a UDP port on its own thread and hands poses to the game as
// the ISOTRAK II driver does (the PoseSource interface, tracker/tracker.hpp): the newest
// without waiting, a watchdog that declares the stream lost after 2 s, a message for the user.
//
// The frame (documented in docs/tracker.md, "opentrack"): x right, y up, z towards the
// trainee, right-handed; the attitude R = Ry(yaw) Rx(pitch) Rz(roll), so a positive pitch
// lifts the forward axis (-z) and a positive yaw turns it to the left (-x). The calibration
// maps this frame into the scene as it maps the ISOTRAK's (identity axes by default).
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "tracker/tracker.hpp"

namespace pourlab::tracker {

/// Bytes in one opentrack datagram.
inline constexpr std::size_t kOpentrackPacketBytes = 48;
/// The port opentrack's UDP output sends to unless told otherwise.
inline constexpr int kOpentrackDefaultPort = 4242;

/// Why a datagram was refused (counted per kind, never applied).
enum class PacketReject : int {
  short_packet,  // fewer than 48 bytes
  long_packet,   // more than 48 bytes
  not_finite,    // a NaN or an infinity among the six values
  out_of_range,  // |position| > 100 m, or an angle outside [-180, 180] degrees
  count_
};
std::string_view describe(PacketReject r);

/// One datagram's values as sent.
struct OpentrackPose {
  double x = 0, y = 0, z = 0;            // cm
  double yaw = 0, pitch = 0, roll = 0;   // degrees
};

/// The datagram's values, or why it is refused. `n` is the datagram's true length (a
/// datagram longer than the buffer it was read into is still "long").
std::variant<OpentrackPose, PacketReject> parse_opentrack_packet(const std::uint8_t* data, std::size_t n);
/// The 48 bytes of a pose (tools/fake-opentrack and the tests send these).
std::array<std::uint8_t, kOpentrackPacketBytes> encode_opentrack_packet(const OpentrackPose& pose);
/// R = Ry(yaw) Rx(pitch) Rz(roll), angles in degrees.
Eigen::Quaterniond from_opentrack_deg(double yaw, double pitch, double roll);
/// The pose as a Record (station 1, the Euler angles kept in euler_deg as yaw, pitch, roll).
Record to_record(const OpentrackPose& pose);

struct OpentrackConfig {
  int port = kOpentrackDefaultPort;
  /// The address to listen on: every interface by default (opentrack often runs on another
  /// machine or a phone), "127.0.0.1" for this machine only.
  std::string bind = "0.0.0.0";
  std::chrono::milliseconds watchdog{2000};           // no valid pose for this long = lost
  std::chrono::milliseconds reconnect_interval{500};  // between attempts to bind the port
  /// Keep every pose (not only the newest) for take_all(), up to this many; 0 = off.
  std::size_t queue_capacity = 0;
};
/// Throws InputError for a port outside 1-65535, a bind address that is not an IPv4
/// address, or a zero watchdog.
void validate(const OpentrackConfig& config);
/// "opentrack[:PORT][,bind=ADDR]" -> the config. Throws InputError naming a bad spec.
OpentrackConfig opentrack_config_from_spec(const std::string& spec);
/// Whether a --input or PORT argument names opentrack ("opentrack" or "opentrack:...").
bool is_opentrack_spec(const std::string& spec);

struct OpentrackStats {
  std::uint64_t datagrams = 0;  // every datagram received
  std::array<std::uint64_t, static_cast<int>(PacketReject::count_)> rejected{};
};

class OpentrackTracker : public PoseSource {
 public:
  /// Validates `config` and starts the listening thread; never blocks.
  explicit OpentrackTracker(OpentrackConfig config);
  ~OpentrackTracker() override;
  OpentrackTracker(const OpentrackTracker&) = delete;
  OpentrackTracker& operator=(const OpentrackTracker&) = delete;

  std::optional<Sample> latest() const override;
  std::size_t take_all(std::vector<Sample>& out) override;
  TrackerStatus status() const override;
  LinkState state() const override;
  std::string where() const override;
  double transfer_seconds() const override { return 0; }
  OpentrackStats stats() const;
  const OpentrackConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Why no valid pose has come during a silent spell: the port could not be opened, no
/// datagram came (opentrack not sending here), or datagrams came and none was valid (a
/// sender of another format). `kind` is "no_port", "dead_line" or "garbage", as for the
/// serial tracker.
Silence diagnose_silence(const OpentrackConfig& config, const TrackerStatus& at_start, const TrackerStatus& now,
                         const OpentrackStats& stats, double seconds);

}  // namespace pourlab::tracker
