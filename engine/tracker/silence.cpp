// What a silent tracker most likely means, in words a user can act on. The three cases
// are told apart by two counters the driver keeps: whether the port ever opened, and how
// many bytes came during the silence (bytes with no valid record among them are what a
// wrong baud rate or a wrong format looks like).
#include <cstdio>

#include "core/text_quote.hpp"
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
