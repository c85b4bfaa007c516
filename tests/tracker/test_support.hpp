#pragma once
// Shared by the tracker tests: fast driver timings (the defaults wait seconds, as a real
// device needs), a polling wait with a generous deadline (a loaded 2-core machine must
// not fail a test that is only slow), and constant-pose motion files.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "tracker/fake_isotrak.hpp"
#include "tracker/opentrack.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker::testing {

/// A UDP port nobody listens on now (bound and released: another process could take it in
/// between, which a test shows as a bind failure, not a wrong answer).
inline int free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(fd);
  return ntohs(a.sin_port);
}

/// Sends datagrams to a port of this machine.
class UdpSender {
 public:
  explicit UdpSender(int port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    to_.sin_family = AF_INET;
    to_.sin_port = htons(static_cast<std::uint16_t>(port));
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~UdpSender() { ::close(fd_); }
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  template <class Bytes>
  void send(const Bytes& b) {
    ::sendto(fd_, b.data(), b.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
  }
  void send(const OpentrackPose& p) { send(encode_opentrack_packet(p)); }

 private:
  int fd_;
  sockaddr_in to_{};
};

inline TrackerConfig fast_config(const std::string& port) {
  TrackerConfig c;
  c.port = port;
  c.stop_wait = std::chrono::milliseconds(50);
  c.status_timeout = std::chrono::milliseconds(300);
  c.reinit_wait = std::chrono::milliseconds(300);
  c.watchdog = std::chrono::milliseconds(1000);  // short for tests, with room for a loaded machine
  c.reconnect_interval = std::chrono::milliseconds(100);
  c.queue_capacity = 100000;
  return c;
}

inline FakeIsotrakConfig fast_device() {
  FakeIsotrakConfig c;
  c.reinit_time = std::chrono::milliseconds(150);
  c.rate_hz = 200;
  return c;
}

/// Polls `done` every 10 ms for up to `limit`; true when it came true.
inline bool eventually(const std::function<bool()>& done, std::chrono::milliseconds limit = std::chrono::seconds(20)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

/// A motion file holding one pose (so every valid record must carry exactly it).
class ConstantMotion {
 public:
  explicit ConstantMotion(const DevicePose& p) {
    static int counter = 0;  // file names within one test process only
    path_ = (std::filesystem::temp_directory_path() /
             ("pourlab-motion-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".txt"))
                .string();
    std::ofstream out(path_);
    out << "# x y z az el roll\n"
        << p.position_cm.x() << ' ' << p.position_cm.y() << ' ' << p.position_cm.z() << ' ' << p.euler_deg.x()
        << ' ' << p.euler_deg.y() << ' ' << p.euler_deg.z() << '\n';
  }
  ~ConstantMotion() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace pourlab::tracker::testing
