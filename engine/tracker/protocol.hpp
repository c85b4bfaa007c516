#pragma once
// Private to engine/tracker: talking to an ISOTRAK II whose state is unknown -- start-up
// (stop the stream, flush, ask for status, escalate to a re-initialisation) and
// configuration (units, encoding, output list, boresight, continuous or polled).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "tracker/serial_line.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

/// The device did not behave like an ISOTRAK II (no status reply even after Ctrl-Y).
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// The driver is being stopped: unwinds out of any wait.
struct Stopped {};

namespace command {
inline constexpr char kContinuousOff = 'c';
inline constexpr char kContinuousOn = 'C';
inline constexpr char kPoll = 'P';
inline constexpr char kAscii = 'F';
inline constexpr char kBinary = 'f';
inline constexpr char kInches = 'U';
inline constexpr char kCentimetres = 'u';
inline constexpr char kStatus = 'S';
inline constexpr char kReinit = 0x19;  // Ctrl-Y
inline constexpr std::size_t kStatusLength = 21;
}  // namespace command

/// A line with the waits the protocol needs: interruptible by `stop`, and every byte read
/// counted in `bytes` (so "nothing came" and "only garbage came" can be told apart).
class Link {
 public:
  Link(SerialLine& line, const std::atomic<bool>& stop, std::atomic<std::uint64_t>& bytes)
      : line_(line), stop_(stop), bytes_(bytes) {}
  SerialLine& line() { return line_; }
  void send(std::string_view bytes) { line_.write(bytes); }
  /// Reads and discards for `d`, then flushes what is left in the driver's buffer.
  void drain(std::chrono::milliseconds d);
  /// Reads until `n` bytes have come or `timeout`; returns what came.
  std::string read_exactly(std::size_t n, std::chrono::milliseconds timeout);
  /// One read of up to `capacity` bytes (counted); throws Stopped when asked to stop.
  std::size_t read_some(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout);

 private:
  SerialLine& line_;
  const std::atomic<bool>& stop_;
  std::atomic<std::uint64_t>& bytes_;
};

/// The status reply check: 21 bytes, the first '2', none with bit 7 set (which bytes read
/// at the wrong baud rate mostly have).
bool valid_status_reply(std::string_view reply);

struct StartupReport {
  bool reinitialised = false;  // the status check failed once and Ctrl-Y was needed
  std::string status;          // the status record
};

/// `c`, wait, flush; `S` and check; on failure CR + Ctrl-Y, wait, `c`, flush, `S` again.
/// Throws ProtocolError with what to check when the device never answers.
StartupReport start_up(Link& link, const TrackerConfig& config);

/// Units, encoding, output list, boresight, then `C` (continuous) -- polled mode sends
/// nothing more; the reader asks with `P`.
void configure(Link& link, const TrackerConfig& config);

}  // namespace pourlab::tracker
