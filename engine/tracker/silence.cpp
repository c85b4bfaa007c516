// What a silent tracker most likely means, in words a user can act on. The three cases
// are told apart by two counters the driver keeps: whether the port ever opened, and how
// many bytes came during the silence (bytes with no valid record among them are what a
// wrong baud rate or a wrong format looks like).
#include <cstdio>

#include "core/text_quote.hpp"
#include "tracker/opentrack.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

Silence diagnose_silence(const TrackerConfig& config, const TrackerStatus& at_start, const TrackerStatus& now,
                         double seconds) {
  char span[32];
  std::snprintf(span, sizeof span, "%.1f s", seconds);
  if (!now.port_opened)
    return {"no_port", "nothing there: " + now.message + " (no valid record in " + span + ")"};
  const std::uint64_t bytes = now.bytes - at_start.bytes;
  if (bytes == 0)
    return {"dead_line", "dead line: " + escaped(config.port, 200) + " is open but not a byte came in " + span +
                             "; check that the tracker is switched on and its cable is in" +
                             (config.flow_control ? ", or try without --flow-control" : "") + " (" + now.message + ")"};
  return {"garbage", std::to_string(bytes) + " bytes in " + span + " but no valid record: wrong baud rate (this run: --baud " +
                         std::to_string(config.baud) + "; the ISOTRAK II runs at 19200 or 115200, set by its switches)" +
                         " or the wrong --format (" + now.message + ")"};
}

}  // namespace pourlab::tracker

namespace pourlab::tracker {

Silence diagnose_silence(const OpentrackConfig& config, const TrackerStatus& at_start, const TrackerStatus& now,
                         const OpentrackStats& stats, double seconds) {
  char span[32];
  std::snprintf(span, sizeof span, "%.1f s", seconds);
  const std::string port = std::to_string(config.port);
  if (!now.port_opened) return {"no_port", "nothing there: " + now.message + " (no valid pose in " + span + ")"};
  if (now.bytes == at_start.bytes)
    return {"dead_line", "no datagram on UDP port " + port + " in " + span +
                             ": is opentrack tracking, with its output set to \"UDP over network\", remote IP this "
                             "machine's and port " + port + "? (a firewall can drop it too)"};
  std::string kinds;
  for (int k = 0; k < static_cast<int>(PacketReject::count_); ++k) {
    const auto n = stats.rejected[static_cast<std::size_t>(k)];
    if (n == 0) continue;
    kinds += (kinds.empty() ? "" : ", ") + std::string(describe(static_cast<PacketReject>(k))) + ": " + std::to_string(n);
  }
  return {"garbage", std::to_string(now.bytes - at_start.bytes) + " bytes on UDP port " + port + " in " + span +
                         " but no valid pose (refused, since the start: " + (kinds.empty() ? "none" : kinds) +
                         "): something other than opentrack's \"UDP over network\" output is sending there"};
}

}  // namespace pourlab::tracker
