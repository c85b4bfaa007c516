// The serial line: libserialport for real ports, termios for pseudo terminals (see the
// header for why). Both open exclusively: TIOCEXCL keeps other openers out (except root),
// and an flock() keeps a second pourlab out even when it runs as root.
#include "tracker/serial_line.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <libserialport.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include "core/text_quote.hpp"

namespace pourlab::tracker {
namespace {

using Kind = SerialError::Kind;

speed_t speed_of(int baud) {
  switch (baud) {
    case 1200: return B1200;
    case 2400: return B2400;
    case 4800: return B4800;
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    default: return 0;
  }
}

std::string errno_text(int e) { return std::strerror(e); }

[[noreturn]] void fail_open(const std::string& port, int e) {
  if (e == ENOENT || e == ENODEV || e == ENXIO)
    throw SerialError(Kind::missing, escaped(port, 200) + ": no such port; is the tracker plugged in? (ls /dev/ttyUSB* /dev/ttyS*)");
  if (e == EBUSY || e == EWOULDBLOCK)
    throw SerialError(Kind::busy, escaped(port, 200) + ": port busy; another program (or another pourlab) has it open");
  if (e == EACCES || e == EPERM)
    throw SerialError(Kind::busy, escaped(port, 200) + ": permission denied; add yourself to the 'dialout' group");
  throw SerialError(Kind::io, escaped(port, 200) + ": cannot open: " + errno_text(e));
}

/// TIOCEXCL plus an advisory lock, so a second opener fails with a clear "busy".
void make_exclusive(int fd, const std::string& port) {
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) fail_open(port, errno == EWOULDBLOCK ? EBUSY : errno);
  ioctl(fd, TIOCEXCL);  // best effort: root ignores it, the flock above still holds
}

/// Waits for input on fd; false on timeout; throws when the line hung up.
bool wait_readable(int fd, std::chrono::milliseconds timeout, const std::string& port) {
  pollfd p{fd, POLLIN, 0};
  const int r = poll(&p, 1, static_cast<int>(timeout.count()));
  if (r < 0) {
    if (errno == EINTR) return false;
    throw SerialError(Kind::io, escaped(port, 200) + ": " + errno_text(errno));
  }
  if (r == 0) return false;
  if (p.revents & POLLIN) return true;
  if (p.revents & (POLLHUP | POLLERR | POLLNVAL))
    throw SerialError(Kind::io, escaped(port, 200) + ": the line hung up (device unplugged?)");
  return false;
}

}  // namespace

bool supported_baud(int baud) { return speed_of(baud) != 0; }
unsigned termios_speed(int baud) { return static_cast<unsigned>(speed_of(baud)); }

struct SerialLine::Backend {
  virtual ~Backend() = default;
  virtual std::size_t read_some(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) = 0;
  virtual void write(std::string_view bytes) = 0;
  virtual void flush_input() = 0;
  virtual const char* name() const = 0;
};

namespace {

class SpBackend final : public SerialLine::Backend {
 public:
  SpBackend(sp_port* port, const LineSettings& s) : port_(port), name_(s.port) {
    if (sp_open(port_, SP_MODE_READ_WRITE) != SP_OK) {
      const int e = sp_last_error_code();
      sp_free_port(port_);
      fail_open(name_, e);
    }
    try {
      int fd = -1;
      if (sp_get_port_handle(port_, &fd) == SP_OK) make_exclusive(fd, name_);
      check(sp_set_baudrate(port_, s.baud), "baud rate " + std::to_string(s.baud));
      check(sp_set_bits(port_, 8), "8 data bits");
      check(sp_set_parity(port_, SP_PARITY_NONE), "no parity");
      check(sp_set_stopbits(port_, 1), "1 stop bit");
      check(sp_set_flowcontrol(port_, s.flow_control ? SP_FLOWCONTROL_RTSCTS : SP_FLOWCONTROL_NONE),
            "flow control");
    } catch (...) {
      sp_close(port_);
      sp_free_port(port_);
      throw;
    }
  }
  ~SpBackend() override {
    int fd = -1;
    if (sp_get_port_handle(port_, &fd) == SP_OK) ioctl(fd, TIOCNXCL);
    sp_close(port_);
    sp_free_port(port_);
  }
  std::size_t read_some(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) override {
    const auto ms = static_cast<unsigned>(std::max<long>(1, static_cast<long>(timeout.count())));
    const sp_return r = sp_blocking_read_next(port_, buffer, capacity, ms);
    if (r < 0) throw SerialError(Kind::io, escaped(name_, 200) + ": read failed: " + last_error());
    return static_cast<std::size_t>(r);
  }
  void write(std::string_view bytes) override {
    const sp_return r = sp_blocking_write(port_, bytes.data(), bytes.size(), 1000);
    if (r < 0 || static_cast<std::size_t>(r) != bytes.size())
      throw SerialError(Kind::io, escaped(name_, 200) + ": write failed (flow control on with no device to answer it?)");
  }
  void flush_input() override { sp_flush(port_, SP_BUF_INPUT); }
  const char* name() const override { return "libserialport"; }

 private:
  static std::string last_error() {
    char* m = sp_last_error_message();
    std::string s = m ? m : "unknown error";
    sp_free_error_message(m);
    return s;
  }
  void check(sp_return r, const std::string& what) {
    if (r != SP_OK)
      throw SerialError(Kind::not_serial, escaped(name_, 200) + ": the port refused " + what + ": " + last_error());
  }
  sp_port* port_;
  std::string name_;
};

class TermiosBackend final : public SerialLine::Backend {
 public:
  explicit TermiosBackend(const LineSettings& s) : name_(s.port) {
    fd_ = ::open(s.port.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) fail_open(name_, errno);
    try {
      if (!isatty(fd_)) throw SerialError(Kind::not_serial, escaped(name_, 200) + ": not a serial port (not a terminal device)");
      make_exclusive(fd_, name_);
      termios t{};
      if (tcgetattr(fd_, &t) != 0) throw SerialError(Kind::not_serial, escaped(name_, 200) + ": cannot read its settings");
      cfmakeraw(&t);
      t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
      t.c_cflag |= CS8 | CLOCAL | CREAD;
      if (s.flow_control) t.c_cflag |= CRTSCTS;
      t.c_cc[VMIN] = 0;
      t.c_cc[VTIME] = 0;
      cfsetispeed(&t, speed_of(s.baud));
      cfsetospeed(&t, speed_of(s.baud));
      if (tcsetattr(fd_, TCSANOW, &t) != 0)
        throw SerialError(Kind::not_serial, escaped(name_, 200) + ": the port refused 8N1 at " + std::to_string(s.baud) + " baud");
    } catch (...) {
      ::close(fd_);
      throw;
    }
  }
  ~TermiosBackend() override {
    ioctl(fd_, TIOCNXCL);  // the flag outlives us while the simulator holds the pty open
    ::close(fd_);
  }
  std::size_t read_some(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) override {
    if (!wait_readable(fd_, timeout, name_)) return 0;
    const ssize_t n = ::read(fd_, buffer, capacity);
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) return 0;
      throw SerialError(Kind::io, escaped(name_, 200) + ": the line is gone: " + errno_text(errno));
    }
    if (n == 0) throw SerialError(Kind::io, escaped(name_, 200) + ": the line hung up");
    return static_cast<std::size_t>(n);
  }
  void write(std::string_view bytes) override {
    std::size_t done = 0;
    int spins = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n > 0) {
        done += static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno != EAGAIN && errno != EINTR)
        throw SerialError(Kind::io, escaped(name_, 200) + ": write failed: " + errno_text(errno));
      if (++spins > 100) throw SerialError(Kind::io, escaped(name_, 200) + ": write timed out");
      pollfd p{fd_, POLLOUT, 0};
      poll(&p, 1, 10);
    }
  }
  void flush_input() override { tcflush(fd_, TCIFLUSH); }
  const char* name() const override { return "termios (pseudo terminal)"; }

 private:
  int fd_ = -1;
  std::string name_;
};

}  // namespace

SerialLine::SerialLine(const LineSettings& s) {
  if (!supported_baud(s.baud))
    throw SerialError(Kind::not_serial, escaped(s.port, 200) + ": unsupported baud rate " + std::to_string(s.baud));
  struct stat st {};
  if (::stat(s.port.c_str(), &st) != 0) fail_open(s.port, errno);
  if (!S_ISCHR(st.st_mode))
    throw SerialError(Kind::not_serial, escaped(s.port, 200) + ": not a serial port (not a character device)");
  sp_port* port = nullptr;
  if (sp_get_port_by_name(s.port.c_str(), &port) == SP_OK)
    backend_ = std::make_unique<SpBackend>(port, s);
  else
    backend_ = std::make_unique<TermiosBackend>(s);  // no sysfs entry: a pseudo terminal
}

SerialLine::~SerialLine() = default;

std::size_t SerialLine::read_some(std::uint8_t* buffer, std::size_t capacity, std::chrono::milliseconds timeout) {
  return backend_->read_some(buffer, capacity, timeout);
}
void SerialLine::write(std::string_view bytes) { backend_->write(bytes); }
void SerialLine::flush_input() { backend_->flush_input(); }
const char* SerialLine::backend() const { return backend_->name(); }

}  // namespace pourlab::tracker
