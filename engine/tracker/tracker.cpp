// The driver: one reader thread per tracker. It owns the line and the parser; the
// simulation only ever touches the seqlock (latest()) and, for status, one short lock.
//
//   connect:  open the port -> start_up -> configure       (retry every reconnect_interval)
//   stream:   read (50 ms timeout) -> parse -> publish      (polled: send P as needed)
//   watchdog: no valid record for `watchdog` -> lost: close, then connect again
#include <thread>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "tracker/protocol.hpp"
#include "tracker/sample_handoff.hpp"
#include "tracker/serial_line.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

using namespace std::chrono;

void validate(const TrackerConfig& c) {
  const std::string where = "tracker " + quote(c.port, 200);
  if (c.port.empty()) throw InputError("tracker: no port given (e.g. /dev/ttyUSB0)");
  if (!supported_baud(c.baud))
    throw InputError(at(where, "unsupported baud rate " + std::to_string(c.baud) +
                                   "; expected one of 1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400"));
  validate(c.format);
  if (c.station < 0 || c.station > 4) throw InputError(at(where, "station must be 0 (any) or 1-4"));
  if (c.head_station < 0 || c.head_station > 4) throw InputError(at(where, "the head's station must be 0 (none) or 1-4"));
  if (c.head_station != 0 && (c.station == 0 || c.station == c.head_station))
    throw InputError(at(where, "the head's station " + std::to_string(c.head_station) + " must differ from the cup's (" +
                                   std::to_string(c.station) + ", which must be 1-4)"));
  if (!c.hemisphere.allFinite() || c.hemisphere.norm() > 1e6)
    throw InputError(at(where, "the hemisphere must be a finite vector (0, 0, 0 = the device's own)"));
  if (c.watchdog.count() <= 0 || c.status_timeout.count() <= 0)
    throw InputError(at(where, "the watchdog and status timeout must be positive"));
}

struct Tracker::Impl {
  explicit Impl(TrackerConfig c)
      : config(std::move(c)), handoff(config.queue_capacity, "connecting"), head_handoff(0, "connecting") {}
  TrackerConfig config;
  SampleHandoff handoff;
  SampleHandoff head_handoff;  // the head station's records (only latest() is used)
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> bytes{0};
  std::atomic<std::uint64_t> rejected{0};
  std::thread thread;

  void sleep_unless_stopped(milliseconds d) {
    const auto end = steady_clock::now() + d;
    while (!stop.load() && steady_clock::now() < end) std::this_thread::sleep_for(milliseconds(10));
  }

  /// Streams until the watchdog fires or the line fails; returns why it stopped.
  std::string stream(Link& link, RecordParser& parser) {
    std::uint8_t buffer[1024];
    auto last_valid = steady_clock::now();
    auto last_poll = steady_clock::time_point{};
    bool awaiting = false;  // polled: a P is outstanding
    std::uint64_t rejected_seen = 0;
    // One per station (records of two receivers interleave). A new connection starts on the
    // configured side: after a re-initialisation the device reports there again.
    std::vector<HemisphereUnfolder> sides(5, HemisphereUnfolder(config.hemisphere));  // stations 0-4
    while (true) {
      if (!config.continuous) {
        const auto now = steady_clock::now();
        if (!awaiting || now - last_poll > config.poll_interval * 10) {
          link.send(std::string(1, command::kPoll));
          last_poll = now;
          awaiting = true;
        }
      }
      const std::size_t n = link.read_some(buffer, sizeof buffer, milliseconds(config.continuous ? 50 : 5));
      const auto arrival = Clock::now();
      if (n) parser.push(buffer, n);
      bool any = false;
      while (auto r = parser.next()) {
        const bool head = config.head_station != 0 && r->station == config.head_station;
        if (!head && config.station != 0 && r->station != config.station) continue;
        const Eigen::Vector3d p = sides[static_cast<std::size_t>(r->station) % sides.size()].unfold(r->position_cm());
        r->position = {p.x(), p.y(), p.z()};
        if (head) {  // the head's records go aside; the cup's alone keep the link alive
          head_handoff.publish(*r, arrival);
          continue;
        }
        handoff.publish(*r, arrival);
        any = true;
      }
      const std::uint64_t rejected_now = parser.stats().rejected_total();
      rejected.fetch_add(rejected_now - rejected_seen, std::memory_order_relaxed);
      rejected_seen = rejected_now;
      if (any) {
        last_valid = arrival;
        awaiting = false;
        if (handoff.state() != LinkState::streaming) handoff.set(LinkState::streaming, "streaming");
      } else if (arrival - last_valid > config.watchdog) {
        const double s = duration<double>(config.watchdog).count();
        return "no valid record for " + std::to_string(s).substr(0, 4) + " s";
      }
    }
  }

  void run() {
    bool lost_before = false;
    while (!stop.load()) {
      try {
        SerialLine line({config.port, config.baud, config.flow_control});
        handoff.update([&](SampleHandoff::Link& l) {
          l.port_opened = true;
          l.message = lost_before ? "reconnecting: starting up" : "starting up";
        });
        Link link(line, stop, bytes);
        start_up(link, config);
        configure(link, config);
        RecordParser parser(config.format);
        handoff.update([](SampleHandoff::Link& l) {
          ++l.connects;
          l.message = "waiting for the first record";
        });
        const std::string why = stream(link, parser);
        lost_before = true;
        handoff.set(LinkState::lost, "tracker lost: " + why + "; reconnecting");
      } catch (const Stopped&) {
        break;
      } catch (const std::exception& e) {  // SerialError, ProtocolError
        handoff.update([&](SampleHandoff::Link& l) {
          if (l.state == LinkState::streaming) l.state = LinkState::lost;
          l.message = (l.state == LinkState::lost ? "tracker lost: " : "") + std::string(e.what());
          lost_before = lost_before || l.state == LinkState::lost;
        });
      }
      sleep_unless_stopped(config.reconnect_interval);
    }
  }
};

Tracker::Tracker(TrackerConfig config) {
  validate(config);
  impl_ = std::make_unique<Impl>(std::move(config));
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

Tracker::~Tracker() {
  impl_->stop.store(true);
  impl_->thread.join();
}

std::optional<Sample> Tracker::latest() const { return impl_->handoff.latest(); }

std::optional<Sample> Tracker::latest_head() const { return impl_->head_handoff.latest(); }

std::size_t Tracker::take_all(std::vector<Sample>& out) { return impl_->handoff.take_all(out); }

TrackerStatus Tracker::status() const {
  return impl_->handoff.status(impl_->bytes.load(std::memory_order_relaxed), impl_->rejected.load(std::memory_order_relaxed));
}

LinkState Tracker::state() const { return impl_->handoff.state(); }

const TrackerConfig& Tracker::config() const { return impl_->config; }

double Tracker::transfer_seconds() const {
  // 8N1: ten bit times a byte.
  return static_cast<double>(record_length(impl_->config.format)) * 10.0 / impl_->config.baud;
}

}  // namespace pourlab::tracker
