// The ISOTRAK II simulator (see fake_isotrak.hpp). One thread: wait for a command byte or
// the next record's time, answer, stream, and apply the configured trouble. The simulator
// keeps its own descriptor of the pty's slave side open, for three reasons: the master
// never sees a hang-up between two openings by the driver; the slave can be put in raw
// mode before anyone opens it (otherwise its echo would send the records straight back);
// and it can read the speed the driver set on the line, which is how a wrong baud rate is
// emulated: when the line's speed differs from the device's, every byte is garbage both
// ways, as on a real line.
#include "tracker/fake_isotrak.hpp"

#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "tracker/protocol.hpp"
#include "tracker/record_encoder.hpp"
#include "tracker/serial_line.hpp"

namespace pourlab::tracker {

using namespace std::chrono;

namespace {

std::vector<DevicePose> read_motion(const std::string& path) {
  std::vector<DevicePose> poses;
  int number = 0;
  for (const auto& v : read_pose_lines(path, "x y z (cm) az el roll (degrees)")) {
    ++number;
    if (std::abs(v[3]) > 180 || std::abs(v[4]) > 90 || std::abs(v[5]) > 180)
      throw InputError(at(escaped(path, 200) + ": pose " + std::to_string(number),
                          "angles out of range (|az|, |roll| <= 180, |el| <= 90)"));
    poses.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
  }
  return poses;
}

// The device's power-on state: ASCII, inches, position + Euler angles.
RecordFormat power_on_format() {
  RecordFormat f = euler_ascii();
  f.units = Units::inches;
  return f;
}

}  // namespace

std::vector<std::array<double, 6>> read_pose_lines(const std::string& path, const std::string& columns) {
  std::ifstream in(path);
  if (!in) throw InputError(at(escaped(path, 200), "cannot open the motion file"));
  std::vector<std::array<double, 6>> poses;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream s(line);
    std::array<double, 6> v{};
    int n = 0;
    while (n < 6 && s >> v[static_cast<std::size_t>(n)]) ++n;
    std::string rest;
    if (n == 0 && !(s.clear(), s >> rest)) continue;  // blank or comment
    if (n != 6 || (s >> rest) || !std::isfinite(v[0] + v[1] + v[2] + v[3] + v[4] + v[5]))
      throw InputError(at(escaped(path, 200) + ":" + std::to_string(number), "expected six numbers: " + columns));
    poses.push_back(v);
  }
  if (poses.empty()) throw InputError(at(escaped(path, 200), "no pose in the motion file"));
  return poses;
}

DevicePose FakeIsotrak::built_in_motion(long n, double rate_hz) {
  const double t = static_cast<double>(n) / rate_hz;
  const double w = 2 * kPi;
  DevicePose p;
  p.position_cm = {25 + 6 * std::sin(w * 0.2 * t), 8 * std::sin(w * 0.13 * t), -4 + 3 * std::cos(w * 0.2 * t)};
  p.euler_deg = {20 * std::sin(w * 0.1 * t), 15 * std::sin(w * 0.17 * t), -10 + 40 * std::sin(w * 0.23 * t)};
  return p;
}

struct FakeIsotrak::Impl {
  FakeIsotrakConfig config;
  std::vector<DevicePose> motion;  // empty: built-in
  int master = -1;
  int slave = -1;
  std::string path;
  std::mt19937_64 rng;
  std::thread thread;
  std::atomic<bool> stop{false};

  mutable std::mutex mutex;  // guards the device state below (the thread and the API)
  FakeIsotrakStats stats;
  bool wedged = false;
  bool suspended = false;
  bool dead = false;
  bool wrong_baud = false;
  LineNoise noise;
  std::optional<DevicePose> held;  // hold(): still at this pose, whatever the motion
  std::optional<DevicePose> held_station[3];  // hold(pose, station): one receiver only (1, 2)
  std::optional<Eigen::Vector3d> hemisphere;  // set by H: reports are mirrored into it
  steady_clock::time_point revive_at = steady_clock::time_point::max();
  steady_clock::time_point reinit_until{};
  std::string pending;  // a multi-byte command until its CR

  explicit Impl(FakeIsotrakConfig c) : config(std::move(c)), rng(config.seed) {
    if (!(config.rate_hz > 0 && config.rate_hz <= 10000)) throw InputError("fake-isotrak: --rate must be in (0, 10000]");
    if (config.stations < 1 || config.stations > 2) throw InputError("fake-isotrak: --stations must be 1 or 2");
    if (!supported_baud(config.baud)) throw InputError("fake-isotrak: unsupported --baud " + std::to_string(config.baud));
    if (!config.motion_file.empty()) motion = read_motion(config.motion_file);
    stats.format = power_on_format();
    stats.continuous = config.streaming_at_start;
    wedged = config.wedged;
    wrong_baud = config.wrong_baud;
    noise = config.noise;
    if (config.dead_after == 0) {  // dead from the start
      dead = true;
      if (config.dead_for.count() >= 0) revive_at = steady_clock::now() + config.dead_for;
    }
    open_pty();
  }

  ~Impl() {
    if (slave >= 0) ::close(slave);
    if (master >= 0) ::close(master);
  }

  void open_pty() {
    master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0)
      throw std::runtime_error("fake-isotrak: cannot open a pseudo terminal");
    char name[128];
    if (ptsname_r(master, name, sizeof name) != 0) throw std::runtime_error("fake-isotrak: ptsname failed");
    path = name;
    slave = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (slave < 0) throw std::runtime_error("fake-isotrak: cannot open " + path);
    termios t{};
    tcgetattr(slave, &t);
    cfmakeraw(&t);
    cfsetispeed(&t, static_cast<speed_t>(termios_speed(config.baud)));
    cfsetospeed(&t, static_cast<speed_t>(termios_speed(config.baud)));
    tcsetattr(slave, TCSANOW, &t);
  }

  /// The line's speed, as the driver set it, against the device's.
  bool garbled_now() {
    termios t{};
    const bool speed_wrong = tcgetattr(slave, &t) == 0 &&
                             cfgetospeed(&t) != static_cast<speed_t>(termios_speed(config.baud));
    return wrong_baud || speed_wrong;
  }

  /// Sends bytes as the line delivers them: garbage at the wrong speed; what does not fit
  /// in the pty's buffer (nobody reading) is lost, as it would be on a real line.
  void send(std::string bytes) {
    if (stats.garbled) {
      std::uniform_int_distribution<int> byte(0, 255);
      for (auto& c : bytes) c = static_cast<char>(byte(rng));
    }
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(master, bytes.data() + done, bytes.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
  }

  DevicePose pose_of(long n, int station) {
    const std::optional<DevicePose>& own = held_station[station >= 1 && station <= 2 ? station : 0];
    DevicePose p = own ? *own
                   : held ? *held
                   : motion.empty() ? built_in_motion(n, config.rate_hz)
                                    : motion[static_cast<std::size_t>(n) % motion.size()];
    if (noise.jitter_cm > 0) {
      std::normal_distribution<double> d(0, noise.jitter_cm);
      for (int k = 0; k < 3; ++k) p.position_cm[k] += d(rng);
    }
    if (hemisphere && p.position_cm.dot(*hemisphere) < 0) p.position_cm = -p.position_cm;
    if (noise.jitter_deg > 0) {
      std::normal_distribution<double> d(0, noise.jitter_deg);
      p.euler_deg[0] = std::clamp(p.euler_deg[0] + d(rng), -180.0, 180.0);
      p.euler_deg[1] = std::clamp(p.euler_deg[1] + d(rng), -90.0, 90.0);
      p.euler_deg[2] = std::clamp(p.euler_deg[2] + d(rng), -180.0, 180.0);
    }
    return p;
  }

  bool chance(double p) { return p > 0 && std::uniform_real_distribution<double>(0, 1)(rng) < p; }

  void send_records() {
    const long n = stats.records;
    for (int station = 1; station <= config.stations; ++station) {
      const bool bad_station = chance(noise.bad_station);
      std::string rec = encode_record(stats.format, bad_station ? 7 : station, ' ', pose_of(n, station));
      if (chance(noise.corrupt)) {
        const std::size_t i = std::uniform_int_distribution<std::size_t>(1, rec.size() - 1)(rng);
        rec[i] = stats.format.encoding == Encoding::binary ? static_cast<char>(rec[i] | 0x80) : 'x';
      }
      if (chance(noise.truncate)) rec.resize(std::uniform_int_distribution<std::size_t>(1, rec.size() - 1)(rng));
      std::string out;
      if (chance(noise.garbage)) {
        const int k = std::uniform_int_distribution<int>(1, 30)(rng);
        std::uniform_int_distribution<int> byte(0, 255);
        for (int i = 0; i < k; ++i) out += static_cast<char>(byte(rng));
      }
      send(out + rec);
    }
    ++stats.records;
    if (config.dead_after >= 0 && stats.records == config.dead_after) {
      dead = true;
      if (config.dead_for.count() >= 0) revive_at = steady_clock::now() + config.dead_for;
    }
  }

  void send_status() {
    // 21 bytes: '2', station, 'S', 16 bytes of identification, CR LF.
    ++stats.status_replies;
    send("21SISOTRAK II  v2.1\r\n");
  }

  void multi_byte_command(const std::string& cmd) {
    if (cmd.empty()) return;
    if (cmd[0] == 'O') {
      RecordFormat f = stats.format;
      f.items.clear();
      std::stringstream s(cmd.substr(1));
      std::string item;
      while (std::getline(s, item, ',')) {
        try {
          f.items.push_back(std::stoi(item));
        } catch (const std::exception&) {
          return;  // the device ignores a command it cannot read
        }
      }
      try {
        validate(f);
        stats.format = f;
      } catch (const InputError&) {
      }
    }
    // H<station>,x,y,z: the hemisphere. From then on a receiver on the other side is
    // reported mirrored into it, as the real device does (it cannot tell p from -p).
    if (cmd[0] == 'H') {
      double x = 0, y = 0, z = 0;
      int station = 0;
      if (std::sscanf(cmd.c_str() + 1, "%d,%lf,%lf,%lf", &station, &x, &y, &z) == 4) hemisphere = Eigen::Vector3d(x, y, z);
    }
    // B, b (boresight), x, v (filters), l (station state): accepted, and they do not change
    // what the simulator sends.
  }

  void command(char c) {
    if (!pending.empty()) {
      if (c == '\r') {
        multi_byte_command(pending);
        pending.clear();
      } else if (pending.size() < 64) {
        pending += c;
      } else {
        pending.clear();
      }
      return;
    }
    switch (c) {
      case 'c': stats.continuous = false; break;
      case 'C': stats.continuous = true; break;
      case 'P': ++stats.polls; if (!suspended) send_records(); break;
      case 'F': stats.format.encoding = Encoding::ascii; if (stats.format.items == std::vector<int>{2, 11}) stats.format.items = {2, 11, 1}; break;
      case 'f': stats.format.encoding = Encoding::binary; stats.format.items = {2, 11}; break;
      case 'U': stats.format.units = Units::inches; break;
      case 'u': stats.format.units = Units::centimetres; break;
      case 'S': if (!wedged) send_status(); break;
      case 0x13: suspended = true; break;
      case 0x11: suspended = false; break;
      case command::kReinit:
        ++stats.reinits;
        reinit_until = steady_clock::now() + config.reinit_time;
        break;
      case 'O': case 'b': case 'B': case 'H': case 'x': case 'v': case 'l': pending = c; break;
      default: break;  // CR, LF, unknown: ignored
    }
  }

  void finish_reinit() {
    reinit_until = {};
    wedged = false;
    suspended = false;
    pending.clear();
    stats.format = power_on_format();
    stats.continuous = config.streaming_at_start;
  }

  void run() {
    const auto period = duration_cast<steady_clock::duration>(duration<double>(1.0 / config.rate_hz));
    auto next_due = steady_clock::now();
    while (!stop.load()) {
      pollfd p{master, POLLIN, 0};
      poll(&p, 1, 2);
      std::lock_guard lock(mutex);
      const auto now = steady_clock::now();
      stats.garbled = garbled_now();
      if (dead && now >= revive_at) {
        dead = false;
        revive_at = steady_clock::time_point::max();
      }
      stats.dead = dead;
      char buffer[256];
      const ssize_t n = ::read(master, buffer, sizeof buffer);
      for (ssize_t i = 0; i < n; ++i) {
        stats.received += buffer[i];
        const bool reiniting = reinit_until != steady_clock::time_point{};
        if (!dead && !stats.garbled && !reiniting) command(buffer[i]);
      }
      if (reinit_until != steady_clock::time_point{}) {
        if (now < reinit_until) continue;
        finish_reinit();
      }
      if (dead || suspended || !stats.continuous) {
        next_due = now;
        continue;
      }
      if (now >= next_due) {
        send_records();
        next_due += period;
        if (now - next_due > 10 * period) next_due = now;  // fell behind (a loaded machine)
      }
    }
  }
};

FakeIsotrak::FakeIsotrak(FakeIsotrakConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

FakeIsotrak::~FakeIsotrak() {
  impl_->stop.store(true);
  impl_->thread.join();
}

const std::string& FakeIsotrak::path() const { return impl_->path; }

void FakeIsotrak::set_dead(bool dead) {
  std::lock_guard lock(impl_->mutex);
  impl_->dead = dead;
  impl_->revive_at = steady_clock::time_point::max();
}

void FakeIsotrak::hold(const DevicePose& pose) {
  std::lock_guard lock(impl_->mutex);
  impl_->held = pose;
}

void FakeIsotrak::hold(const DevicePose& pose, int station) {
  if (station < 1 || station > 2) throw InputError("fake-isotrak: hold: station must be 1 or 2");
  std::lock_guard lock(impl_->mutex);
  impl_->held_station[station] = pose;
}

void FakeIsotrak::set_wrong_baud(bool wrong) {
  std::lock_guard lock(impl_->mutex);
  impl_->wrong_baud = wrong;
}

void FakeIsotrak::set_noise(const LineNoise& noise) {
  std::lock_guard lock(impl_->mutex);
  impl_->noise = noise;
}

FakeIsotrakStats FakeIsotrak::stats() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stats;
}

}  // namespace pourlab::tracker
