// fake-opentrack: sends opentrack's "UDP over network" datagrams (tracker/opentrack.hpp)
// from a scripted pose path, with the trouble a network and a wrong sender bring on demand,
// so the tests and a developer with no webcam can play `--input opentrack:PORT`.
#include <CLI/CLI.hpp>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "tracker/fake_isotrak.hpp"
#include "tracker/opentrack.hpp"

namespace {

using pourlab::InputError;
using pourlab::tracker::OpentrackPose;

std::vector<OpentrackPose> read_motion(const std::string& path) {
  std::vector<OpentrackPose> poses;
  for (const auto& v : pourlab::tracker::read_pose_lines(path, "x y z (cm) yaw pitch roll (degrees)"))
    poses.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
  return poses;
}

/// A cup held in front of the camera, moved about and tilted to pour and back.
OpentrackPose built_in_motion(long n, double rate_hz) {
  const double t = static_cast<double>(n) / rate_hz, w = 2 * M_PI;
  return {6 * std::sin(w * 0.2 * t), 4 * std::sin(w * 0.13 * t), 3 * std::cos(w * 0.2 * t),
          10 * std::sin(w * 0.1 * t), 5 * std::sin(w * 0.17 * t), 30 - 30 * std::cos(w * 0.11 * t)};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fake-opentrack: sends opentrack's \"UDP over network\" datagrams (six little-endian doubles:\n"
               "x, y, z in cm, yaw, pitch, roll in degrees) from a pose path, with trouble on demand.\n"
               "Probabilities are per datagram; a damaged datagram replaces the pose it would have carried.",
               "fake-opentrack"};
  std::string host = "127.0.0.1", motion_file;
  int port = pourlab::tracker::kOpentrackDefaultPort;
  double rate = 60, seconds = 0, jitter_cm = 0, jitter_deg = 0, p_short = 0, p_long = 0, p_nan = 0;
  long count = 0, dead_after = -1, dead_for_ms = -1;
  std::uint64_t seed = 1;
  app.add_option("--port", port, "UDP port to send to")->capture_default_str()->check(CLI::Range(1, 65535));
  app.add_option("--host", host, "IPv4 address to send to")->capture_default_str();
  app.add_option("--rate", rate, "datagrams per second")->capture_default_str()->check(CLI::Range(0.1, 10000.0));
  app.add_option("--motion", motion_file, "pose path: one 'x y z yaw pitch roll' (cm, degrees) per datagram, looped");
  app.add_option("--jitter", jitter_cm, "position noise, sigma in cm")->check(CLI::Range(0.0, 100.0));
  app.add_option("--jitter-deg", jitter_deg, "angle noise, sigma in degrees")->check(CLI::Range(0.0, 90.0));
  app.add_option("--short", p_short, "probability of a datagram cut short")->check(CLI::Range(0.0, 1.0));
  app.add_option("--long", p_long, "probability of a datagram with bytes after the six values")->check(CLI::Range(0.0, 1.0));
  app.add_option("--nan", p_nan, "probability of a NaN among the values")->check(CLI::Range(0.0, 1.0));
  app.add_option("--dead-after", dead_after, "stop sending after this many datagrams");
  app.add_option("--dead-for-ms", dead_for_ms, "... and start again after this long (ms)");
  app.add_option("--count", count, "quit after this many datagrams (0: no limit)");
  app.add_option("--seconds", seconds, "quit after this long (0: run until interrupted)");
  app.add_option("--seed", seed, "seed of the noise")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  sigset_t signals;  // SIGINT/SIGTERM end the loop between datagrams (no handler, no flag)
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  try {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(port));
    if (inet_pton(AF_INET, host.c_str(), &to.sin_addr) != 1)
      throw InputError("--host " + pourlab::quote(host, 100) + ": not an IPv4 address");
    const std::vector<OpentrackPose> motion = motion_file.empty() ? std::vector<OpentrackPose>{} : read_motion(motion_file);
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) throw std::runtime_error("cannot make a UDP socket");
    std::fprintf(stderr, "fake-opentrack: sending to %s:%d at %g Hz (Ctrl-C to stop)\n", host.c_str(), port, rate);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const auto period = std::chrono::duration<double>(1.0 / rate);
    const auto start = std::chrono::steady_clock::now();
    auto next = start;
    long sent = 0, damaged = 0;
    std::chrono::steady_clock::time_point dead_since{};
    for (long n = 0;; ++n) {
      const auto now = std::chrono::steady_clock::now();
      if (seconds > 0 && now - start >= std::chrono::duration<double>(seconds)) break;
      if (count > 0 && sent >= count) break;
      // Dead from the datagram numbered --dead-after on, for --dead-for-ms (or for good).
      if (dead_after >= 0 && n == dead_after) dead_since = now;
      const bool dead = dead_since != std::chrono::steady_clock::time_point{} &&
                        (dead_for_ms < 0 || now - dead_since < std::chrono::milliseconds(dead_for_ms));
      if (!dead) {
        OpentrackPose p = motion.empty() ? built_in_motion(n, rate) : motion[static_cast<std::size_t>(n) % motion.size()];
        p.x += jitter_cm * gauss(rng);
        p.y += jitter_cm * gauss(rng);
        p.z += jitter_cm * gauss(rng);
        p.yaw += jitter_deg * gauss(rng);
        p.pitch += jitter_deg * gauss(rng);
        p.roll += jitter_deg * gauss(rng);
        std::vector<std::uint8_t> bytes;
        const auto packet = pourlab::tracker::encode_opentrack_packet(p);
        bytes.assign(packet.begin(), packet.end());
        const double r = uniform(rng);
        if (r < p_short) {
          bytes.resize(1 + static_cast<std::size_t>(uniform(rng) * 46));
          ++damaged;
        } else if (r < p_short + p_long) {
          bytes.resize(bytes.size() + 4, 0);
          ++damaged;
        } else if (r < p_short + p_long + p_nan) {
          const auto nan = pourlab::tracker::encode_opentrack_packet({std::nan(""), 0, 0, 0, 0, 0});
          std::copy(nan.begin(), nan.begin() + 8, bytes.begin() + 8 * static_cast<long>(uniform(rng) * 5.999));
          ++damaged;
        }
        ::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
        ++sent;
      }
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      const auto wait = next - std::chrono::steady_clock::now();
      if (wait > std::chrono::steady_clock::duration::zero()) {
        const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count();
        timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
        if (sigtimedwait(&signals, nullptr, &ts) > 0) break;
      }
    }
    ::close(fd);
    std::fprintf(stderr, "fake-opentrack: sent %ld datagrams (%ld damaged)\n", sent, damaged);
  } catch (const InputError& e) {
    std::fprintf(stderr, "fake-opentrack: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake-opentrack: %s\n", e.what());
    return 1;
  }
  return 0;
}
