#pragma once
// The pose device a command names: a serial port (the ISOTRAK II) or opentrack[:UDP]
// (opentrack's UDP output), opened the same way by `pourlab tracker` and `pourlab calibrate`,
// with the silence diagnosis that fits it.
#include <functional>
#include <memory>
#include <string>

#include "tracker/tracker.hpp"

namespace pourlab::app {

struct OpenedTracker {
  std::unique_ptr<tracker::PoseSource> device;
  tracker::Device kind = tracker::Device::isotrak;
  /// Why no valid record came in the last `seconds`, from the status at their start.
  std::function<tracker::Silence(const tracker::TrackerStatus& at_start, double seconds)> diagnose;
};

/// `serial` is the configuration a serial port gets (its port field is set from `port`);
/// an opentrack spec ignores it. Every record is queued (take_all) up to `queue_capacity`.
/// Throws InputError naming a bad spec or configuration.
OpenedTracker open_tracker(const std::string& port, tracker::TrackerConfig serial, std::size_t queue_capacity);

}  // namespace pourlab::app
