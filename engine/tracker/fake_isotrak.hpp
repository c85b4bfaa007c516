#pragma once
// The ISOTRAK II simulator: a device on a pseudo terminal that answers the commands the
// driver sends and streams records, with every kind of trouble a real line has on demand.
// Part of engine/tracker's public face because three users share it -- tools/fake-isotrak
// (a developer with no tracker), the tests, and the benchmarks.
#include <Eigen/Core>

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tracker/tracker.hpp"

namespace pourlab::tracker {

/// What the receiver is doing, in the source frame: position in cm, attitude as the
/// ISOTRAK's Euler angles (degrees, R = Rz(az) Ry(el) Rx(roll)).
struct DevicePose {
  Eigen::Vector3d position_cm = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler_deg = Eigen::Vector3d::Zero();  // azimuth, elevation, roll
};

/// Trouble on the line, each a probability per record (0..1) except the jitter.
struct LineNoise {
  double garbage = 0;      // a burst of 1-30 random bytes before the record
  double truncate = 0;     // the record cut short
  double bad_station = 0;  // the record claims station 7
  double corrupt = 0;      // one byte of the record damaged
  double jitter_cm = 0;    // Gaussian measurement noise on the position (sigma, cm)
  double jitter_deg = 0;   // ... on each Euler angle (sigma, degrees)
};

struct FakeIsotrakConfig {
  int baud = 19200;                 // the device's rate; a line set to another is garbage
  double rate_hz = 60;              // records per second per station when streaming
  bool streaming_at_start = false;  // continuous output already on (also after Ctrl-Y)
  bool wedged = false;              // ignores `S` until re-initialised with Ctrl-Y
  std::chrono::milliseconds reinit_time{3000};  // silent this long after Ctrl-Y
  int stations = 1;                 // receivers streaming: 1 or 2
  LineNoise noise;
  bool wrong_baud = false;          // garbage whatever the line's speed
  long dead_after = -1;             // the line dies after this many records (-1: never)
  std::chrono::milliseconds dead_for{-1};  // ... and comes back after this long (-1: never)
  /// A pose path: one "x y z az el roll" (cm, degrees) per line, '#' comments, one line per
  /// record, looped. Empty: the built-in motion.
  std::string motion_file;
  std::uint64_t seed = 1;
};

struct FakeIsotrakStats {
  long records = 0;           // records sent (including damaged ones)
  long polls = 0;             // `P` commands answered
  long status_replies = 0;
  long reinits = 0;           // Ctrl-Y received
  std::string received;       // every byte the driver sent, in order (for the tests)
  bool continuous = false;
  bool dead = false;
  bool garbled = false;       // the line's speed is not the device's (or wrong_baud)
  RecordFormat format;        // what it sends now
};

/// A pose path file: one line of six numbers per pose, '#' starts a comment, blank lines
/// skipped. Throws InputError naming the file and line for anything else (`columns` says
/// what the six are, for the message). Shared with tools/fake-opentrack.
std::vector<std::array<double, 6>> read_pose_lines(const std::string& path, const std::string& columns);

class FakeIsotrak {
 public:
  /// Opens the pseudo terminal and starts the device. Throws InputError for a bad motion
  /// file or config, std::runtime_error when no pty can be had.
  explicit FakeIsotrak(FakeIsotrakConfig config);
  ~FakeIsotrak();
  FakeIsotrak(const FakeIsotrak&) = delete;
  FakeIsotrak& operator=(const FakeIsotrak&) = delete;

  /// The port to open, e.g. /dev/pts/3.
  const std::string& path() const;
  void set_dead(bool dead);  // the line dies (no bytes either way) / comes back
  void set_wrong_baud(bool wrong);
  void set_noise(const LineNoise& noise);
  /// The receiver holds still at `pose` from the next record on (instead of its motion), as
  /// a trainee holding the cup on a mark does; the in-game calibration's tests use it.
  void hold(const DevicePose& pose);
  /// The same for one station's receiver only (1 or 2: the cup's and the head's), which then
  /// holds still while the other keeps its motion or its own hold.
  void hold(const DevicePose& pose, int station);
  FakeIsotrakStats stats() const;

  /// Record n of the built-in motion at `rate_hz`: the receiver circling 25 cm in front
  /// of the source, tilting and turning, with coordinates and angles of both signs.
  static DevicePose built_in_motion(long n, double rate_hz);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pourlab::tracker
