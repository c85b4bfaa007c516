// The opentrack listener: one thread per OpentrackTracker that binds the UDP port, checks
// every datagram and publishes the valid poses through the same seqlock hand-off as the
// serial driver (opentrack.hpp). A datagram carries no sequence number, so the order of
// arrival is the order of the poses; nothing is ever applied from a refused datagram.
//
//   bind:     the port (retry every reconnect_interval while it is taken)
//   stream:   poll 50 ms -> read every waiting datagram -> check -> publish
//   watchdog: no valid pose for `watchdog` -> lost (the socket stays bound: opentrack
//             resumes sending and the stream is back with its first valid pose)
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <thread>

#include "core/errors.hpp"
#include "tracker/opentrack.hpp"
#include "tracker/sample_handoff.hpp"

namespace pourlab::tracker {

using namespace std::chrono;

struct OpentrackTracker::Impl {
  explicit Impl(OpentrackConfig c) : config(std::move(c)), handoff(config.queue_capacity, "opening the UDP port") {}
  OpentrackConfig config;
  SampleHandoff handoff;
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> bytes{0};
  mutable std::mutex stats_mutex;  // guards stats
  OpentrackStats stats;
  std::thread thread;

  std::string where() const { return "opentrack:" + std::to_string(config.port); }

  void sleep_unless_stopped(milliseconds d) {
    const auto end = steady_clock::now() + d;
    while (!stop.load() && steady_clock::now() < end) std::this_thread::sleep_for(milliseconds(10));
  }

  /// The bound socket, or -1 with the reason in `why`.
  int open_socket(std::string& why) const {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0) {
      why = std::string("cannot make a UDP socket: ") + std::strerror(errno);
      return -1;
    }
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(config.port));
    inet_pton(AF_INET, config.bind.c_str(), &addr.sin_addr);  // validated
    if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
      const int e = errno;
      ::close(fd);
      why = "cannot listen on UDP " + config.bind + ":" + std::to_string(config.port) + ": " + std::strerror(e) +
            (e == EADDRINUSE ? " (another pourlab, or opentrack's own UDP input, has the port)" : "");
      return -1;
    }
    return fd;
  }

  /// Reads every datagram waiting on `fd`; returns how many valid poses it published.
  int drain(int fd) {
    int valid = 0;
    std::uint8_t buffer[2048];
    while (true) {
      // MSG_TRUNC: the datagram's true length even when longer than the buffer.
      const ssize_t n = ::recv(fd, buffer, sizeof buffer, MSG_TRUNC | MSG_DONTWAIT);
      if (n < 0) break;  // EAGAIN: nothing more (or an error the next poll shows again)
      const auto arrival = Clock::now();
      const auto size = static_cast<std::size_t>(n);
      bytes.fetch_add(size, std::memory_order_relaxed);
      const auto parsed = parse_opentrack_packet(buffer, size);
      {
        std::lock_guard lock(stats_mutex);
        ++stats.datagrams;
        if (const auto* why = std::get_if<PacketReject>(&parsed)) ++stats.rejected[static_cast<std::size_t>(*why)];
      }
      if (const auto* pose = std::get_if<OpentrackPose>(&parsed)) {
        handoff.publish(to_record(*pose), arrival);
        ++valid;
      }
    }
    return valid;
  }

  void stream(int fd) {
    auto last_valid = steady_clock::now();
    bool streaming = false;
    while (!stop.load()) {
      pollfd p{fd, POLLIN, 0};
      ::poll(&p, 1, 50);
      const int valid = drain(fd);
      const auto now = steady_clock::now();
      if (valid > 0) {
        last_valid = now;
        if (!streaming) {
          streaming = true;
          handoff.update([](SampleHandoff::Link& l) {
            ++l.connects;
            l.state = LinkState::streaming;
            l.message = "streaming";
          });
        }
      } else if (streaming && now - last_valid > config.watchdog) {
        streaming = false;
        char s[32];
        std::snprintf(s, sizeof s, "%.1f s", duration<double>(config.watchdog).count());
        handoff.set(LinkState::lost, std::string("tracker lost: no valid pose from opentrack for ") + s +
                                 "; waiting for it (is opentrack still tracking?)");
      }
    }
  }

  void run() {
    while (!stop.load()) {
      std::string why;
      const int fd = open_socket(why);
      if (fd < 0) {
        handoff.update([&](SampleHandoff::Link& l) { l.message = why; });
        sleep_unless_stopped(config.reconnect_interval);
        continue;
      }
      handoff.update([&](SampleHandoff::Link& l) {
        l.port_opened = true;
        l.message = "listening on UDP " + config.bind + ":" + std::to_string(config.port) +
                    ", waiting for opentrack's first pose";
      });
      stream(fd);
      ::close(fd);
    }
  }
};

OpentrackTracker::OpentrackTracker(OpentrackConfig config) {
  validate(config);
  impl_ = std::make_unique<Impl>(std::move(config));
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

OpentrackTracker::~OpentrackTracker() {
  impl_->stop.store(true);
  impl_->thread.join();
}

std::optional<Sample> OpentrackTracker::latest() const { return impl_->handoff.latest(); }

std::size_t OpentrackTracker::take_all(std::vector<Sample>& out) { return impl_->handoff.take_all(out); }

TrackerStatus OpentrackTracker::status() const {
  std::uint64_t rejected = 0;
  for (auto n : stats().rejected) rejected += n;
  return impl_->handoff.status(impl_->bytes.load(std::memory_order_relaxed), rejected);
}

LinkState OpentrackTracker::state() const { return impl_->handoff.state(); }

std::string OpentrackTracker::where() const { return impl_->where(); }

OpentrackStats OpentrackTracker::stats() const {
  std::lock_guard lock(impl_->stats_mutex);
  return impl_->stats;
}

const OpentrackConfig& OpentrackTracker::config() const { return impl_->config; }

}  // namespace pourlab::tracker
