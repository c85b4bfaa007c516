#include "app/support_tracker.hpp"

#include "tracker/opentrack.hpp"

namespace pourlab::app {

OpenedTracker open_tracker(const std::string& port, tracker::TrackerConfig serial, std::size_t queue_capacity) {
  OpenedTracker out;
  if (tracker::is_opentrack_spec(port)) {
    tracker::OpentrackConfig config = tracker::opentrack_config_from_spec(port);
    config.queue_capacity = queue_capacity;
    auto device = std::make_unique<tracker::OpentrackTracker>(config);
    const tracker::OpentrackTracker* udp = device.get();
    out.diagnose = [config, udp](const tracker::TrackerStatus& at_start, double seconds) {
      return tracker::diagnose_silence(config, at_start, udp->status(), udp->stats(), seconds);
    };
    out.device = std::move(device);
    out.kind = tracker::Device::opentrack;
    return out;
  }
  serial.port = port;
  serial.queue_capacity = queue_capacity;
  tracker::validate(serial);
  auto device = std::make_unique<tracker::Tracker>(serial);
  const tracker::Tracker* line = device.get();
  out.diagnose = [serial, line](const tracker::TrackerStatus& at_start, double seconds) {
    return tracker::diagnose_silence(serial, at_start, line->status(), seconds);
  };
  out.device = std::move(device);
  return out;
}

}  // namespace pourlab::app
