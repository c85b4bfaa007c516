// The driver: one reader thread per tracker. It owns the line and the parser; the
// simulation only ever touches the seqlock (latest()) and, for status, one short lock.
//
//   connect:  open the port -> start_up -> configure       (retry every reconnect_interval)
//   stream:   read (50 ms timeout) -> parse -> publish      (polled: send P as needed)
//   watchdog: no valid record for `watchdog` -> lost: close, then connect again
#include <deque>
#include <mutex>
#include <thread>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "tracker/protocol.hpp"
#include "tracker/seqlock.hpp"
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
  if (!c.hemisphere.allFinite() || c.hemisphere.norm() > 1e6)
    throw InputError(at(where, "the hemisphere must be a finite vector (0, 0, 0 = the device's own)"));
  if (c.watchdog.count() <= 0 || c.status_timeout.count() <= 0)
    throw InputError(at(where, "the watchdog and status timeout must be positive"));
}

struct Tracker::Impl {
  TrackerConfig config;
  SeqLock<Sample> newest;
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> bytes{0};
  std::atomic<std::uint64_t> records{0};
  std::atomic<std::uint64_t> rejected{0};
  std::atomic<LinkState> atomic_state{LinkState::connecting};  // = state, readable lock-free
  mutable std::mutex mutex;  // guards the fields below
  LinkState state = LinkState::connecting;
  std::string message = "connecting";
  bool port_opened = false;
  int connects = 0;
  std::deque<Sample> queue;
  std::thread thread;

  void set(LinkState s, std::string m) {
    std::lock_guard lock(mutex);
    state = s;
    atomic_state.store(s);
    message = std::move(m);
  }

  void sleep_unless_stopped(milliseconds d) {
    const auto end = steady_clock::now() + d;
    while (!stop.load() && steady_clock::now() < end) std::this_thread::sleep_for(milliseconds(10));
  }

  void publish(const Record& r, Clock::time_point arrival) {
    Sample s{r, arrival, records.load(std::memory_order_relaxed) + 1};
    newest.store(s);
    records.store(s.sequence, std::memory_order_release);
    if (config.queue_capacity > 0) {
      std::lock_guard lock(mutex);
      if (queue.size() >= config.queue_capacity) queue.pop_front();
      queue.push_back(s);
    }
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
        if (config.station != 0 && r->station != config.station) continue;
        const Eigen::Vector3d p = sides[static_cast<std::size_t>(r->station) % sides.size()].unfold(r->position_cm());
        r->position = {p.x(), p.y(), p.z()};
        publish(*r, arrival);
        any = true;
      }
      const std::uint64_t rejected_now = parser.stats().rejected_total();
      rejected.fetch_add(rejected_now - rejected_seen, std::memory_order_relaxed);
      rejected_seen = rejected_now;
      if (any) {
        last_valid = arrival;
        awaiting = false;
        std::unique_lock lock(mutex);
        if (state != LinkState::streaming) {
          state = LinkState::streaming;
          atomic_state.store(state);
          message = "streaming";
        }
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
        {
          std::lock_guard lock(mutex);
          port_opened = true;
          message = lost_before ? "reconnecting: starting up" : "starting up";
        }
        Link link(line, stop, bytes);
        start_up(link, config);
        configure(link, config);
        RecordParser parser(config.format);
        {
          std::lock_guard lock(mutex);
          ++connects;
          message = "waiting for the first record";
        }
        const std::string why = stream(link, parser);
        lost_before = true;
        set(LinkState::lost, "tracker lost: " + why + "; reconnecting");
      } catch (const Stopped&) {
        break;
      } catch (const std::exception& e) {  // SerialError, ProtocolError
        std::unique_lock lock(mutex);
        if (state == LinkState::streaming) state = LinkState::lost;
        atomic_state.store(state);
        message = (state == LinkState::lost ? "tracker lost: " : "") + std::string(e.what());
        lost_before = lost_before || state == LinkState::lost;
      }
      sleep_unless_stopped(config.reconnect_interval);
    }
  }
};

Tracker::Tracker(TrackerConfig config) : impl_(std::make_unique<Impl>()) {
  validate(config);
  impl_->config = std::move(config);
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

Tracker::~Tracker() {
  impl_->stop.store(true);
  impl_->thread.join();
}

std::optional<Sample> Tracker::latest() const { return impl_->newest.load(); }

std::size_t Tracker::take_all(std::vector<Sample>& out) {
  std::lock_guard lock(impl_->mutex);
  const std::size_t n = impl_->queue.size();
  out.insert(out.end(), impl_->queue.begin(), impl_->queue.end());
  impl_->queue.clear();
  return n;
}

TrackerStatus Tracker::status() const {
  TrackerStatus s;
  s.bytes = impl_->bytes.load(std::memory_order_relaxed);
  s.records = impl_->records.load(std::memory_order_acquire);
  s.rejected = impl_->rejected.load(std::memory_order_relaxed);
  std::lock_guard lock(impl_->mutex);
  s.state = impl_->state;
  s.message = impl_->message;
  s.port_opened = impl_->port_opened;
  s.connects = impl_->connects;
  return s;
}

LinkState Tracker::state() const { return impl_->atomic_state.load(); }

const TrackerConfig& Tracker::config() const { return impl_->config; }

}  // namespace pourlab::tracker
