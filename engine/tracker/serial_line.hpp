#pragma once
// Private to engine/tracker: one open serial line, 8N1, raw, exclusive. Real ports go
// through libserialport. libserialport 0.1.1 refuses a pseudo terminal (it looks the port
// up in /sys/class/tty, where a pty has no entry), so for a pty -- the device simulator --
// the same settings are applied with termios; everything above this class is the same.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "tracker/tracker.hpp"

namespace pourlab::tracker {

struct LineSettings {
  std::string port;
  int baud = 19200;
  bool flow_control = false;  // hardware RTS/CTS
};

class SerialLine {
 public:
  /// Opens and configures the port; throws SerialError (missing, busy, not a serial port,
  /// or a setting refused) with a message that says what to check.
  explicit SerialLine(const LineSettings& settings);
  ~SerialLine();
  SerialLine(const SerialLine&) = delete;
  SerialLine& operator=(const SerialLine&) = delete;

  /// Waits up to `timeout` for bytes; returns how many were read (0 = none came). Throws
  /// SerialError(io) when the line is gone (unplugged, the simulator closed).
  std::size_t read_some(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout);
  /// Writes all of `bytes` or throws SerialError(io).
  void write(std::string_view bytes);
  /// Drops whatever the device sent that has not been read yet.
  void flush_input();
  /// "libserialport" or "termios (pseudo terminal)".
  const char* backend() const;

  struct Backend;

 private:
  std::unique_ptr<Backend> backend_;
};

/// True for the baud rates termios and libserialport both support.
bool supported_baud(int baud);
/// The termios speed_t constant for `baud` (0 when unsupported).
unsigned termios_speed(int baud);

}  // namespace pourlab::tracker
