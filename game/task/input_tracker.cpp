// The tracker input (see input_tracker.hpp).
#include "task/input_tracker.hpp"

#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/strict_number.hpp"
#include "core/text_quote.hpp"

namespace pourlab::task {

TrackerInput::TrackerInput(tracker::TrackerConfig config, tracker::Calibration calibration)
    : tracker_(std::make_unique<tracker::Tracker>(std::move(config))), calibration_(std::move(calibration)) {
  tracker::validate(calibration_);
}

void TrackerInput::set_calibration(tracker::Calibration calibration) {
  tracker::validate(calibration);
  calibration_ = std::move(calibration);
}

std::string TrackerInput::name() const { return "tracker:" + tracker_->config().port; }

InputSample TrackerInput::sample(double, const geometry::Pose& current) {
  InputSample out;
  const auto newest = tracker_->latest();
  if (!newest || tracker_->state() != tracker::LinkState::streaming) {
    // Only here, off the common path, does the input take the status lock.
    out.valid = false;
    out.pose = current;
    out.message = "tracker " + tracker_->config().port + ": " + tracker_->status().message;
    return out;
  }
  out.pose = calibration_.vessel_pose(newest->record, previous_);
  previous_ = out.pose.orientation;
  if (anchor_) {
    offset_ = anchor_->position - out.pose.position;
    anchor_.reset();
  }
  out.pose.position += offset_;
  return out;
}

std::unique_ptr<PoseInput> make_tracker_input(const std::string& spec, const std::string& calibration_path,
                                              const std::string& root) {
  const std::string prefix = "tracker:";
  if (spec.rfind(prefix, 0) != 0 || spec.size() == prefix.size())
    throw InputError("--input " + quote(spec) + ": expected tracker:PORT, e.g. tracker:/dev/ttyUSB0");
  std::stringstream parts(spec.substr(prefix.size()));
  tracker::TrackerConfig config;
  std::getline(parts, config.port, ',');
  for (std::string option; std::getline(parts, option, ',');) {
    const auto eq = option.find('=');
    const std::string key = option.substr(0, eq), value = eq == std::string::npos ? "" : option.substr(eq + 1);
    if (key == "baud") {
      // Strict: std::stoi read "96x" as 96 and "1e9" as 1.
      config.baud = static_cast<int>(parse_int(value, "--input " + quote(spec) + ": baud", 1, std::numeric_limits<int>::max()));
    } else if (key == "format" && (value == "ascii" || value == "binary")) {
      config.format = value == "ascii" ? tracker::quaternion_ascii() : tracker::quaternion_binary();
    } else {
      throw InputError("--input " + quote(spec) + ": unknown option " + quote(option) + ", expected baud=B or format=ascii|binary");
    }
  }
  tracker::validate(config);
  return std::make_unique<TrackerInput>(std::move(config),
                                        tracker::load_calibration_or_default(calibration_path, root));
}

}  // namespace pourlab::task
