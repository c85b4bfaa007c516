// Start-up and configuration of the ISOTRAK II (docs/tracker.md, "Protocol as the driver speaks it"). The device
// may be streaming when the port opens (its records would bury the status reply), may have
// been left in binary or another output list, or may be wedged; the sequence below copes
// with each without assuming anything about the state it was left in.
#include "tracker/protocol.hpp"

#include <cstdio>
#include <thread>

namespace pourlab::tracker {

using namespace std::chrono;

std::size_t Link::read_some(std::uint8_t* buffer, std::size_t capacity, milliseconds timeout) {
  if (stop_.load(std::memory_order_relaxed)) throw Stopped{};
  const std::size_t n = line_.read_some(buffer, capacity, timeout);
  bytes_.fetch_add(n, std::memory_order_relaxed);
  return n;
}

void Link::drain(milliseconds d) {
  const auto end = steady_clock::now() + d;
  std::uint8_t buffer[512];
  while (true) {
    const auto left = duration_cast<milliseconds>(end - steady_clock::now());
    if (left.count() <= 0) break;
    read_some(buffer, sizeof buffer, std::min(left, milliseconds(50)));
  }
  line_.flush_input();
}

std::string Link::read_exactly(std::size_t n, milliseconds timeout) {
  const auto end = steady_clock::now() + timeout;
  std::string out;
  std::uint8_t buffer[64];
  while (out.size() < n) {
    const auto left = duration_cast<milliseconds>(end - steady_clock::now());
    if (left.count() <= 0) break;
    const std::size_t got = read_some(buffer, std::min(sizeof buffer, n - out.size()), std::min(left, milliseconds(50)));
    out.append(reinterpret_cast<const char*>(buffer), got);
  }
  return out;
}

bool valid_status_reply(std::string_view reply) {
  if (reply.size() != command::kStatusLength || reply[0] != '2') return false;
  for (char c : reply)
    if (static_cast<unsigned char>(c) & 0x80) return false;
  return true;
}

namespace {

bool status_check(Link& link, const TrackerConfig& config, std::string& reply) {
  link.send(std::string(1, command::kStatus));
  reply = link.read_exactly(command::kStatusLength, config.status_timeout);
  return valid_status_reply(reply);
}

}  // namespace

StartupReport start_up(Link& link, const TrackerConfig& config) {
  StartupReport report;
  link.send(std::string(1, command::kContinuousOff));
  link.drain(config.stop_wait);
  if (status_check(link, config, report.status)) return report;

  // Escalate: a CR ends any half-sent command, Ctrl-Y re-initialises; the device is silent
  // (or babbling) for seconds and comes back in its power-on state, perhaps streaming.
  report.reinitialised = true;
  link.send("\r");
  link.send(std::string(1, command::kReinit));
  link.drain(config.reinit_wait);
  link.send(std::string(1, command::kContinuousOff));
  link.drain(config.stop_wait);
  if (status_check(link, config, report.status)) return report;
  throw ProtocolError("no valid status reply to 'S', even after re-initialising with Ctrl-Y (" +
                      std::to_string(report.status.size()) +
                      " bytes came back): check the baud rate (--baud), the cable and that it is an ISOTRAK II");
}

void configure(Link& link, const TrackerConfig& config) {
  const RecordFormat& f = config.format;
  std::string s;
  s += f.units == Units::inches ? command::kInches : command::kCentimetres;
  s += f.encoding == Encoding::binary ? command::kBinary : command::kAscii;
  s += output_list_command(f);
  const int station = config.station == 0 ? 1 : config.station;
  s += config.boresight ? 'B' : 'b';
  s += std::to_string(station);
  s += '\r';
  if (!config.hemisphere.isZero()) {
    char h[96];
    std::snprintf(h, sizeof h, "H%d,%g,%g,%g\r", station, config.hemisphere.x(), config.hemisphere.y(),
                  config.hemisphere.z());
    s += h;
  }
  link.send(s);
  // Nothing should come back to these; whatever does (an old record in flight) goes.
  link.drain(milliseconds(20));
  if (config.continuous) link.send(std::string(1, command::kContinuousOn));
}

}  // namespace pourlab::tracker
