#pragma once
// The public face of engine/tracker: the Polhemus 3SPACE ISOTRAK II on a serial line.
//
//   RecordParser  bytes -> records: finds records by their header, checks every field and
//                 the terminator, resynchronises after garbage, never yields a record that
//                 failed a check (protocol facts: docs/tracker.md).
//   Tracker       the driver: a reader thread that opens the port (libserialport), brings
//                 the device out of an unknown state, configures it, and hands the newest
//                 record to the simulation without ever making it wait (a seqlock); a
//                 watchdog declares the tracker lost after 2 s and reconnects by itself.
//   Calibration   tracker frame (z down, cm) -> scene (y up, cm) and the vessel's
//                 theta, phi, psi; saved and loaded as JSON.
//
// Units: everything that leaves this header is in cm; angles in radians except the Euler
// angles of a record, which are the device's degrees. The device simulator has its own
// header (tracker/fake_isotrak.hpp).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/geometry.hpp"

namespace pourlab::tracker {

using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------------
// Records

enum class Encoding { ascii, binary };
enum class Units { inches, centimetres };

/// What the device sends: its output list (ISOTRAK II items 0 = one space, 1 = CR LF,
/// 2 = position, 4 = Euler angles, 5-7 = direction cosines, 11 = quaternion), the encoding
/// and the units of ASCII positions. Binary records exist only for the list 2,11 (the one
/// layout a public source documents) and are always scaled to cm.
struct RecordFormat {
  Encoding encoding = Encoding::ascii;
  std::vector<int> items = {2, 11, 1};
  Units units = Units::centimetres;
  /// Station characters a header may carry ('1', '2' on an ISOTRAK II).
  std::string stations = "12";
};

/// The three layouts the driver configures: position + Euler angles (2,4,1), position +
/// quaternion (2,11,1) in ASCII, and 2,11 in binary.
RecordFormat euler_ascii();
RecordFormat quaternion_ascii();
RecordFormat quaternion_binary();

/// Throws pourlab::InputError naming the problem (unknown item, binary with another list,
/// no position item, an empty station set).
void validate(const RecordFormat& format);
/// Bytes in one record on the wire (47 for 2,4,1 ASCII; 20 for binary 2,11).
std::size_t record_length(const RecordFormat& format);
/// The output-list command for `format`, e.g. "O2,11,1\r".
std::string output_list_command(const RecordFormat& format);

/// One valid record, in the tracker's own frame (source frame, +z down). Plain data, so it
/// can pass through the lock-free hand-off.
struct Record {
  int station = 0;          // 1 or 2
  char status = ' ';        // stylus state: '@' pressed, '*' released, or ' '
  std::array<double, 3> position{};     // cm
  /// Receiver attitude, scalar first (w, x, y, z): the rotation whose columns are the
  /// receiver's axes in the source frame. From item 11, 4 or 5-7, whichever came first.
  std::array<double, 4> quaternion{1, 0, 0, 0};
  bool has_euler = false;
  std::array<double, 3> euler_deg{};    // azimuth, elevation, roll (item 4), degrees

  Eigen::Vector3d position_cm() const { return {position[0], position[1], position[2]}; }
  Eigen::Quaterniond attitude() const {
    return Eigen::Quaterniond(quaternion[0], quaternion[1], quaternion[2], quaternion[3]);
  }
};

/// Follows the receiver across the hemisphere's boundary. The device reports r = s q for
/// the true position q, s = sign(q . h): a receiver crossing the plane q . h = 0 makes the
/// reports jump from r to about -r (docs/tracker.md, "The hemisphere": "crossing into the other hemisphere flips
/// signs"). Such a jump -- from a report near the plane (|r . h| < 1/4 |r|) to one closer
/// to -r than to r, within `max_step_cm` of -r -- toggles the side, and reports on the far
/// side are given back as -r. Attitudes are not affected. Zero h: nothing is unfolded.
class HemisphereUnfolder {
 public:
  explicit HemisphereUnfolder(Eigen::Vector3d hemisphere, double max_step_cm = 5.0)
      : h_(hemisphere.normalized()), on_(hemisphere.norm() > 0), max_step_(max_step_cm) {}
  /// The true position for a reported one (cm); call once per record, in order.
  Eigen::Vector3d unfold(const Eigen::Vector3d& reported);
  bool crossed() const { return crossed_; }

 private:
  Eigen::Vector3d h_;
  bool on_;
  double max_step_;
  bool has_last_ = false;
  bool crossed_ = false;
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();  // the last report as the device sent it
};

/// R = Rz(az) Ry(el) Rx(roll), angles in degrees (the ISOTRAK's Euler convention).
Eigen::Quaterniond from_euler_deg(double azimuth, double elevation, double roll);

/// Why a candidate record was dropped (counted per kind; the first byte of the candidate
/// is then dropped and the search for the next header goes on).
enum class Reject : int {
  bad_field,       // a 7-character field that is not a right-aligned number
  out_of_range,    // a value outside what the device can send (|angle| > 180, |q| > 1, ...)
  bad_quaternion,  // a quaternion far from unit length
  bad_terminator,  // item 0 or 1 not a space or CR LF
  bad_bit7,        // binary: a byte other than the first with bit 7 set, or a bad mask byte
  bad_header,      // binary: the header bytes inside the record are not 0, station, status
  count_
};
std::string_view describe(Reject r);

struct ParserStats {
  std::uint64_t bytes = 0;       // bytes fed
  std::uint64_t records = 0;     // valid records yielded
  std::uint64_t skipped = 0;     // bytes dropped while looking for a header
  std::array<std::uint64_t, static_cast<int>(Reject::count_)> rejected{};
  std::uint64_t rejected_total() const;
};

/// The record parser: push bytes as they come, pull records. Never throws on bad bytes.
class RecordParser {
 public:
  explicit RecordParser(RecordFormat format);  // validates the format
  ~RecordParser();
  RecordParser(RecordParser&&) noexcept;
  RecordParser& operator=(RecordParser&&) noexcept;

  void push(const std::uint8_t* data, std::size_t n);
  void push(std::string_view bytes) {
    push(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  /// The next valid record, if the bytes pushed so far hold one.
  std::optional<Record> next();
  /// Forget buffered bytes (after a flush of the line); statistics stay.
  void clear();
  const ParserStats& stats() const;
  const RecordFormat& format() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---------------------------------------------------------------------------------------
// The driver

/// The serial line could not be used: the message names the port and what to check.
class SerialError : public std::runtime_error {
 public:
  enum class Kind { missing, busy, not_serial, io };
  SerialError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

struct TrackerConfig {
  std::string port;                 // e.g. /dev/ttyUSB0
  int baud = 19200;                 // VRPN's default; 115200 is the other common rate
  bool flow_control = false;        // hardware RTS/CTS (drivers disagree; off by default)
  RecordFormat format = quaternion_ascii();
  bool continuous = true;           // false: polled, one `P` per record
  int station = 1;                  // records of other stations are ignored; 0 = any
  /// A second receiver on the trainee's head (the head-coupled view, docs/rendering.md,
  /// "Stereo"): its records are kept apart, for latest_head(); 0 = none. Not `station`,
  /// and `station` must then name one (not 0 = any).
  int head_station = 0;
  bool boresight = false;           // send `B<station>` (the device's own boresight)
  /// The half-space the receiver works in, sent as `H<station>,x,y,z` (the ISOTRAK cannot
  /// tell p from -p and reports the point on this side). Default: forward (+x, where the
  /// default calibration expects the cup). Zero: leave the device's own setting. The
  /// driver also follows the receiver across the boundary (HemisphereUnfolder).
  Eigen::Vector3d hemisphere = Eigen::Vector3d::UnitX();
  using ms = std::chrono::milliseconds;
  ms stop_wait{200};                // after `c`, before the flush
  ms status_timeout{1000};          // for the 21-byte status reply to `S`
  ms reinit_wait{15000};            // after CR + Ctrl-Y (VRPN waits 20 s, others 10-15 s)
  ms watchdog{2000};                // no valid record for this long = lost
  ms reconnect_interval{500};       // between attempts to reopen a lost tracker
  ms poll_interval{15};             // polled mode: the longest wait before asking again
  /// Keep every record (not only the newest) for take_all(), up to this many; 0 = off.
  /// For consumers that must see each record (the `pourlab tracker` command), not the game.
  std::size_t queue_capacity = 0;
};
/// Throws InputError for a bad baud rate, station, format or a zero watchdog.
void validate(const TrackerConfig& config);

/// A record as handed to the simulation.
struct Sample {
  Record record;
  Clock::time_point arrival;   // when the read that completed the record returned
  std::uint64_t sequence = 0;  // 1, 2, ...: valid records since the driver started
};

enum class LinkState { connecting, streaming, lost };

struct TrackerStatus {
  LinkState state = LinkState::connecting;
  std::string message;             // what is happening / what went wrong, for the user
  bool port_opened = false;        // the port has been opened at least once
  std::uint64_t bytes = 0;         // every byte read from the line
  std::uint64_t records = 0;       // valid records of the selected station
  std::uint64_t rejected = 0;      // candidate records that failed a check
  int connects = 0;                // successful start-ups (1 + reconnections)
};

/// A pose device read on its own thread -- the ISOTRAK II on a serial line (Tracker) or
/// opentrack's UDP output (OpentrackTracker, tracker/opentrack.hpp) -- as the game's tracker
/// input, the calibration and `pourlab tracker` see it: the newest record without waiting,
/// every record for a consumer that must see each, and the link's state in words.
class PoseSource {
 public:
  virtual ~PoseSource() = default;
  /// The newest record, or nothing before the first. Lock-free, wait-free for practical
  /// purposes (a reader retries only while the writer is mid-copy of ~150 bytes).
  virtual std::optional<Sample> latest() const = 0;
  /// Moves the queued records (a queue capacity > 0) into `out`; returns how many.
  virtual std::size_t take_all(std::vector<Sample>& out) = 0;
  virtual TrackerStatus status() const = 0;
  /// The link state alone, lock-free (for the simulation's every step).
  virtual LinkState state() const = 0;
  /// The device as the user named it: "/dev/ttyUSB0", "opentrack:4242".
  virtual std::string where() const = 0;
  /// Seconds one record spends on the wire before it arrives (a serial record's bytes at
  /// the baud rate; a UDP datagram's is negligible): the part of the input's latency that
  /// the arrival time cannot show (docs/tracker.md, "Smoothing and prediction").
  virtual double transfer_seconds() const = 0;
  /// The newest record of the head's station (TrackerConfig::head_station), or nothing:
  /// none configured, none yet, or a device with one station.
  virtual std::optional<Sample> latest_head() const { return std::nullopt; }
};

class Tracker : public PoseSource {
 public:
  /// Validates `config` and starts the reader thread; never blocks on the device.
  explicit Tracker(TrackerConfig config);
  ~Tracker() override;  // stops the thread (within about one read timeout) and closes the port
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;

  std::optional<Sample> latest() const override;
  std::size_t take_all(std::vector<Sample>& out) override;
  TrackerStatus status() const override;
  LinkState state() const override;
  std::string where() const override { return config().port; }
  double transfer_seconds() const override;
  std::optional<Sample> latest_head() const override;
  const TrackerConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Why no valid record has come during a silent spell, for the user, from the status at
/// its start and now: nothing there (the port never opened), a dead line (open, but not a
/// byte), or garbage (bytes, no valid record: the wrong baud rate or format). Says what to
/// check; `kind` is "no_port", "dead_line" or "garbage".
struct Silence {
  std::string kind;
  std::string message;
};
Silence diagnose_silence(const TrackerConfig& config, const TrackerStatus& at_start, const TrackerStatus& now,
                         double seconds);

// ---------------------------------------------------------------------------------------
// Calibration: tracker frame -> scene frame

/// scene position = scene_origin + gain * S (p - tracker_origin), S = Ry(yaw) * axes;
/// vessel rotation = S * A * L^T * S^T where A is the receiver attitude and L the attitude
/// recorded with the cup held level (so holding it level gives the identity, and a turn
/// of the real cup about any axis turns the vessel about the same axis in the scene).
struct Calibration {
  /// Rows: scene axes in tracker coordinates. Default: tracker x (forward, away from the
  /// trainee) -> scene -z, tracker y (right) -> scene +x, tracker z (down) -> scene -y.
  Eigen::Matrix3d axes = (Eigen::Matrix3d() << 0, 1, 0, 0, 0, -1, -1, 0, 0).finished();
  double yaw = 0;                                        // radians, about scene y
  double gain = 1;                                       // scene cm per tracker cm
  Eigen::Vector3d tracker_origin = Eigen::Vector3d(25, 0, 0);  // cm, tracker frame
  Eigen::Vector3d scene_origin = Eigen::Vector3d(0, 12, 0);    // cm, scene frame
  Eigen::Quaterniond level = Eigen::Quaterniond::Identity();   // receiver attitude, level cup
  /// The lever arm: from the receiver to the vessel's C, in the vessel's own frame (scene cm,
  /// y up; not scaled by the gain -- it is a place on the virtual vessel). A receiver on the
  /// cup's side or handle makes the cup turn about the receiver unless this is set: the
  /// vessel is at scene_position(p) + R * receiver_offset. Zero: the receiver is at C.
  Eigen::Vector3d receiver_offset = Eigen::Vector3d::Zero();
  /// The station's screen and where the trainee's eyes are, for stereo viewing and the
  /// head-coupled perspective (docs/rendering.md, "Stereo"): the picture's size as shown
  /// (cm) and the eyes' distance from it (cm). Files without the keys mean these defaults
  /// (a 24-inch 16:9 monitor at 60 cm).
  double screen_width_cm = 53.1, screen_height_cm = 29.9;
  double viewing_distance_cm = 60;
  /// Where the head's receiver reads (tracker frame, cm) when the eyes are centred in front
  /// of the screen at the viewing distance; none = where it reads first in a session.
  std::optional<Eigen::Vector3d> head_rest;

  /// S = Ry(yaw) * axes: tracker axes to scene axes.
  Eigen::Matrix3d to_scene() const;
  Eigen::Vector3d scene_position(const Eigen::Vector3d& tracker_cm) const;
  Eigen::Matrix3d vessel_rotation(const Eigen::Quaterniond& attitude) const;
  /// The vessel's pose for a record. `previous` picks theta (and so psi) where the
  /// decomposition is singular and keeps the angles continuous.
  geometry::Pose vessel_pose(const Record& r, const geometry::Orientation& previous = {}) const;
};

/// Throws InputError unless the calibration is usable (orthonormal right-handed axes,
/// finite numbers, gain > 0, unit quaternion).
void validate(const Calibration& c);

/// R = Rz(theta) Rx(phi) Ry(psi) -> (theta, phi, psi), phi in [-pi/2, pi/2]. At phi = +-pi/2
/// (the vessel's axis along world z) only theta + psi is defined: theta is kept from
/// `previous` and psi takes the rest. Angles are unwrapped towards `previous`.
geometry::Orientation decompose(const Eigen::Matrix3d& R, const geometry::Orientation& previous = {});

/// What the terminal or in-game procedure measured, all in the tracker frame (cm).
struct CalibrationMarks {
  Eigen::Quaterniond level = Eigen::Quaterniond::Identity();  // attitude with the cup held level
  Eigen::Vector3d mark_a = Eigen::Vector3d::Zero();  // receiver position at the first mark
  Eigen::Vector3d mark_b = Eigen::Vector3d::Zero();  // ... at the second mark (both zero until
                                                     // measured: never left unset, which
                                                     // GCC rightly warned about in copies)
  Eigen::Vector3d scene_a{-10, 12, 0};  // where the marks are in the scene (cm)
  Eigen::Vector3d scene_b{10, 12, 0};
  /// Where the receiver sits on the cup (Calibration::receiver_offset). The marks are where
  /// the vessel's C is when the cup stands level on them.
  Eigen::Vector3d receiver_offset = Eigen::Vector3d::Zero();
};
/// The mean pose of the records of a still cup, for the calibration's steps: positions by
/// the mean, attitudes by the normalised sum of sign-aligned quaternions (q and -q are one
/// attitude; exact enough for the small spread of a hand holding a cup still).
class PoseAverage {
 public:
  void add(const Record& r);
  long count() const { return count_; }
  Eigen::Vector3d position() const;      // cm, tracker frame; zero when count() == 0
  Eigen::Quaterniond attitude() const;   // identity when count() == 0

 private:
  long count_ = 0;
  Eigen::Vector3d position_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector4d attitude_sum_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d first_ = Eigen::Vector4d::Zero();
};

/// Builds a calibration from the marks: the yaw turns the marks' direction onto the scene
/// marks' (in the horizontal plane), the gain matches their distance (unless `fixed_gain`
/// > 0), mark a maps onto scene a. Throws InputError when the marks are too close (< 2 cm)
/// or one above the other.
Calibration calibrate(const CalibrationMarks& marks, const Eigen::Matrix3d& axes,
                      double fixed_gain = 0);

std::string to_json(const Calibration& c);
/// Parses a calibration file's text; `where` names it in errors.
Calibration calibration_from_json(std::string_view text, const std::string& where);
Calibration load_calibration(const std::string& path);
/// Writes the file (creating its folder).
void save_calibration(const Calibration& c, const std::string& path);
/// Which device a calibration is for: each has its own frame, so its own file.
enum class Device { isotrak, opentrack };
/// Where `pourlab calibrate` saves by default: $XDG_CONFIG_HOME/pourlab/calibration.json
/// (calibration-opentrack.json for opentrack), else under ~/.config.
std::string user_calibration_path(Device device = Device::isotrak);
/// The default shipped with the data: assets/calibration/default.json (opentrack.json) under `root`.
std::string shipped_calibration_path(const std::string& root, Device device = Device::isotrak);
/// `path` if given; else the user's file if it exists; else the shipped default. Returns
/// the calibration and, in `from`, the file it came from.
Calibration load_calibration_or_default(const std::string& path, const std::string& root, std::string* from = nullptr,
                                        Device device = Device::isotrak);

}  // namespace pourlab::tracker
