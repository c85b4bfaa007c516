// The tracker inputs (see input_tracker.hpp).
#include "task/input_tracker.hpp"

#include <algorithm>
#include <limits>
#include <sstream>
#include <vector>

#include "core/errors.hpp"
#include "core/strict_number.hpp"
#include "core/text_quote.hpp"
#include "tracker/opentrack.hpp"

namespace pourlab::task {

TrackerInput::TrackerInput(std::unique_ptr<tracker::PoseSource> source, tracker::Calibration calibration,
                           std::optional<tracker::PoseFilterParams> filter)
    : source_(std::move(source)), calibration_(std::move(calibration)) {
  tracker::validate(calibration_);
  if (filter) filter_.emplace(*filter);
}

TrackerInput::TrackerInput(tracker::TrackerConfig config, tracker::Calibration calibration)
    : TrackerInput(std::make_unique<tracker::Tracker>(std::move(config)), std::move(calibration), std::nullopt) {}

void TrackerInput::set_calibration(tracker::Calibration calibration) {
  tracker::validate(calibration);
  calibration_ = std::move(calibration);
}

std::string TrackerInput::name() const {
  const std::string where = source_->where();
  return tracker::is_opentrack_spec(where) ? where : "tracker:" + where;
}

std::optional<Eigen::Vector3d> TrackerInput::head_offset() const {
  const auto head = source_->latest_head();
  if (!head) return std::nullopt;
  const Eigen::Vector3d p = head->record.position_cm();
  if (!head_rest_) head_rest_ = calibration_.head_rest.value_or(p);
  // The screen faces the trainee as the scene does: its axes are the scene's (the
  // calibration's axes without the yaw, which turns the table's marks, not the screen).
  return Eigen::Vector3d(calibration_.axes * (p - *head_rest_));
}

InputSample TrackerInput::sample(double sim_t, const geometry::Pose& current) {
  InputSample out;
  const auto newest = source_->latest();
  if (!newest || source_->state() != tracker::LinkState::streaming) {
    // Only here, off the common path, does the input take the status lock.
    out.valid = false;
    out.pose = current;
    const std::string where = source_->where();
    out.message = (tracker::is_opentrack_spec(where) ? where : "tracker " + where) + ": " + source_->status().message;
    if (filter_) filter_->reset();  // a stream that comes back starts afresh, not from before the gap
    filtered_sequence_ = 0;
    lost_ = true;
    return out;
  }
  const auto now = tracker::Clock::now();
  last_latency_ = source_->transfer_seconds() + std::chrono::duration<double>(now - newest->arrival).count();
  tracker::Record record = newest->record;
  if (filter_) {
    if (newest->sequence != filtered_sequence_) {
      // Arrival times, from a fixed origin so the doubles keep their resolution.
      const double t = std::chrono::duration<double>(newest->arrival.time_since_epoch()).count();
      filter_->add(t, record.position_cm(), record.attitude());
      filtered_sequence_ = newest->sequence;
    }
    const Eigen::Vector3d p = filter_->predicted_position(last_latency_);
    const Eigen::Quaterniond q = filter_->predicted_attitude(last_latency_);
    record.position = {p.x(), p.y(), p.z()};
    record.quaternion = {q.w(), q.x(), q.y(), q.z()};
  }
  out.pose = calibration_.vessel_pose(record, previous_);
  previous_ = out.pose.orientation;
  if (anchor_) {
    offset_ = anchor_->position - out.pose.position;
    anchor_.reset();
  }
  out.pose.position += offset_;
  // Back after a loss: ease from where the vessel stood (the world did not move it while
  // the input was invalid) to the hand, in simulation time, so a replay sees the same.
  if (lost_ && streamed_) ease_.start(current, sim_t);
  lost_ = false;
  streamed_ = true;
  out.pose = ease_.apply(out.pose, sim_t);
  return out;
}

bool is_tracker_spec(const std::string& spec) {
  return (spec.rfind("tracker:", 0) == 0 && spec.size() > 8) || tracker::is_opentrack_spec(spec);
}

namespace {

/// Takes a `,raw` option out of the spec; true when there was one.
bool take_raw(std::string& spec) {
  bool raw = false;
  std::string kept;
  std::stringstream parts(spec);
  bool first = true;
  for (std::string part; std::getline(parts, part, ',');) {
    if (!first && part == "raw") {
      raw = true;
      continue;
    }
    kept += (first ? "" : ",") + part;
    first = false;
  }
  spec = kept;
  return raw;
}

}  // namespace

std::unique_ptr<PoseInput> make_tracker_input(const std::string& given, const std::string& calibration_path,
                                              const std::string& root) {
  std::string spec = given;
  const bool raw = take_raw(spec);
  const std::optional<tracker::PoseFilterParams> filter =
      raw ? std::nullopt : std::optional<tracker::PoseFilterParams>(tracker::PoseFilterParams{});
  if (tracker::is_opentrack_spec(spec)) {
    tracker::OpentrackConfig config = tracker::opentrack_config_from_spec(spec);
    return std::make_unique<TrackerInput>(
        std::make_unique<tracker::OpentrackTracker>(std::move(config)),
        tracker::load_calibration_or_default(calibration_path, root, nullptr, tracker::Device::opentrack), filter);
  }
  const std::string prefix = "tracker:";
  if (spec.rfind(prefix, 0) != 0 || spec.size() == prefix.size())
    throw InputError("--input " + quote(given) + ": expected tracker:PORT, e.g. tracker:/dev/ttyUSB0, or opentrack:PORT");
  std::stringstream parts(spec.substr(prefix.size()));
  tracker::TrackerConfig config;
  std::getline(parts, config.port, ',');
  std::vector<std::string> seen;
  for (std::string option; std::getline(parts, option, ',');) {
    const auto eq = option.find('=');
    const std::string key = option.substr(0, eq), value = eq == std::string::npos ? "" : option.substr(eq + 1);
    // head=2 with play --head-station 3 (which appends head=3) took the last in silence.
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throw InputError("--input " + quote(given) + ": " + quote(key) +
                       " is given twice (once: head=N or play --head-station N, not both)");
    seen.push_back(key);
    if (key == "baud") {
      // Strict: std::stoi read "96x" as 96 and "1e9" as 1.
      config.baud = static_cast<int>(parse_int(value, "--input " + quote(given) + ": baud", 1, std::numeric_limits<int>::max()));
    } else if (key == "head") {
      config.head_station = static_cast<int>(parse_int(value, "--input " + quote(given) + ": head", 1, 4));
    } else if (key == "format" && (value == "ascii" || value == "binary")) {
      config.format = value == "ascii" ? tracker::quaternion_ascii() : tracker::quaternion_binary();
    } else {
      throw InputError("--input " + quote(given) + ": unknown option " + quote(option) +
                       ", expected baud=B, format=ascii|binary, head=N or raw");
    }
  }
  tracker::validate(config);
  return std::make_unique<TrackerInput>(std::make_unique<tracker::Tracker>(std::move(config)),
                                        tracker::load_calibration_or_default(calibration_path, root), filter);
}

}  // namespace pourlab::task
