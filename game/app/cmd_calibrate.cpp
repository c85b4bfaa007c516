// `pourlab calibrate PORT`: the calibration procedure at the terminal. Hold the cup level
// and press Enter; put it on the first mark, Enter; on the second mark, Enter. From that it
// computes the boresight (level attitude), the heading of the source against the scene
// (yaw), the gain and the offset, and saves them where the tracker input finds them.
#include <chrono>
#include <limits>
#include <optional>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/support_numbers.hpp"
#include "app/support_stereo.hpp"
#include "app/support_tracker.hpp"
#include "core/angles.hpp"
#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "tracker/opentrack.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::app {
namespace {

// Mark positions and the receiver offset at most this far (cm) from the origin: 1 km.
constexpr double kMaxSceneCm = 1e5;

struct CalibrateArgs {
  std::string port;
  int baud = 19200;
  std::string out;
  std::vector<double> scene_a{-10, 12, 0}, scene_b{10, 12, 0};
  std::vector<double> receiver_offset{0, 0, 0};
  std::optional<double> gain;  // absent: the marks' distance ratio
  double measure = 0.5;
  double silence = 3.0;  // as `pourlab tracker`: give up when no record comes for this long
  // The station's screen and viewing distance, saved for stereo (docs/rendering.md, "Stereo").
  double screen_width_cm = tracker::Calibration{}.screen_width_cm, screen_height_cm = tracker::Calibration{}.screen_height_cm;
  double viewing_distance_cm = tracker::Calibration{}.viewing_distance_cm;
  bool json = false;
};

constexpr const char* kHelp =
    "Three steps, each confirmed with Enter: hold the cup level (upright) and still; put it on\n"
    "mark A (left); put it on mark B (right). Each step averages the records of --measure\n"
    "seconds. The marks' scene positions (--scene-a, --scene-b, cm, y up) set the offset and,\n"
    "unless --gain is given, the gain: scene distance / real distance (more than 1 makes the\n"
    "virtual cup move more than the real one). The file is JSON (docs/tracker.md); by default\n"
    "it goes to $XDG_CONFIG_HOME/pourlab/calibration.json (~/.config/...), which\n"
    "`pourlab play --input tracker:PORT` loads; without it the shipped default is used.\n"
    "PORT opentrack[:UDP] calibrates opentrack's output (calibration-opentrack.json, which\n"
    "`--input opentrack:UDP` loads); --baud does not apply to it.";

/// Averages the records of `seconds` (tracker::PoseAverage).
tracker::PoseAverage measure(tracker::PoseSource& device, double seconds) {
  std::vector<tracker::Sample> all;
  device.take_all(all);
  all.clear();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  device.take_all(all);
  if (all.empty())
    throw std::runtime_error("no record came while measuring (" + device.status().message + ")");
  tracker::PoseAverage m;
  for (const auto& s : all) m.add(s.record);
  return m;
}

bool wait_enter(const char* prompt) {
  std::fprintf(stderr, "%s, then press Enter: ", prompt);
  std::string line;
  const bool ok = static_cast<bool>(std::getline(std::cin, line));
  std::fprintf(stderr, "\n");
  return ok;
}

Eigen::Vector3d vec3(const std::vector<double>& v, const char* name) {
  if (v.size() != 3) throw InputError(std::string("calibrate: ") + name + " takes three numbers X Y Z (cm)");
  return {v[0], v[1], v[2]};
}

int run_calibrate(const CalibrateArgs& a) {
  tracker::TrackerConfig serial;
  serial.baud = a.baud;
  const bool opentrack = tracker::is_opentrack_spec(a.port);
  if (!opentrack) {
    serial.port = a.port;
    tracker::validate(serial);
  }
  if (!(a.measure > 0 && a.measure <= 10)) throw InputError("calibrate: --measure must be in (0, 10] seconds");
  if (!(a.silence > 0)) throw InputError("calibrate: --silence must be in (0, 3600) seconds");
  tracker::CalibrationMarks marks;
  marks.scene_a = vec3(a.scene_a, "--scene-a");
  marks.scene_b = vec3(a.scene_b, "--scene-b");
  marks.receiver_offset = vec3(a.receiver_offset, "--receiver-offset");
  if (!marks.receiver_offset.allFinite() || marks.receiver_offset.norm() > 1000)
    throw InputError("calibrate: --receiver-offset must be finite numbers within 10 m");
  // --gain 0 used to mean "from the marks" silently; a typed gain must be a real one.
  if (a.gain && !(*a.gain > 0)) 
    throw InputError("calibrate: --gain must be > 0 (leave it out to take the marks' distance ratio)");
  const tracker::Device kind = opentrack ? tracker::Device::opentrack : tracker::Device::isotrak;
  const std::string out = a.out.empty() ? tracker::user_calibration_path(kind) : a.out;

  OpenedTracker opened = open_tracker(a.port, serial, 100000);
  tracker::PoseSource& device = *opened.device;
  std::fprintf(stderr, "calibrate: waiting for the tracker on %s ...\n", escaped(a.port, 200).c_str());
  // Gives up as `pourlab tracker` does, with the same diagnosis (nothing there, a dead line,
  // garbage), rather than wait on a port that will never stream (/dev/null, a missing one).
  const auto start = tracker::Clock::now();
  const tracker::TrackerStatus at_start = device.status();
  while (device.state() != tracker::LinkState::streaming) {
    if (tracker::Clock::now() - start >= std::chrono::duration<double>(a.silence)) {
      std::fprintf(stderr, "pourlab calibrate: %s\n",
                   opened.diagnose(at_start, a.silence).message.c_str());
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  try {
    if (!wait_enter("1/3: hold the cup level (upright) and still")) throw InputError("calibrate: input ended at step 1");
    marks.level = measure(device, a.measure).attitude();
    if (!wait_enter("2/3: put the cup on mark A (left)")) throw InputError("calibrate: input ended at step 2");
    marks.mark_a = measure(device, a.measure).position();
    if (!wait_enter("3/3: put the cup on mark B (right)")) throw InputError("calibrate: input ended at step 3");
    marks.mark_b = measure(device, a.measure).position();
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    std::fprintf(stderr, "pourlab calibrate: %s\n", e.what());
    return 1;
  }
  // Each device's own frame: the ISOTRAK's source (z down), opentrack's (y up, z towards the trainee).
  const Eigen::Matrix3d axes = opentrack ? Eigen::Matrix3d::Identity() : tracker::Calibration{}.axes;
  tracker::Calibration c = tracker::calibrate(marks, axes, a.gain.value_or(0));
  c.screen_width_cm = a.screen_width_cm;
  c.screen_height_cm = a.screen_height_cm;
  c.viewing_distance_cm = a.viewing_distance_cm;
  tracker::save_calibration(c, out);
  if (a.json) {
    nlohmann::json j = nlohmann::json::parse(tracker::to_json(c));
    j["file"] = out;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("saved %s\n", out.c_str());
    std::printf("gain   %.4g (scene cm per real cm)\n", c.gain);
    std::printf("yaw    %.2f deg (source heading against the scene)\n", c.yaw * 180 / kPi);
    std::printf("marks  %.2f cm apart on the table\n", (marks.mark_b - marks.mark_a).norm());
  }
  return 0;
}

}  // namespace

void register_calibrate(CLI::App& app, Selected& selected) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand("calibrate", "calibrate the tracker: level, then two marks (at the terminal)");
  cmd->footer(kHelp);
  cmd->add_option("PORT", args->port, "serial port, e.g. /dev/ttyUSB0, or opentrack[:UDP]")->required();
  add_whole_option(*cmd, "--baud", args->baud, "baud rate", 1, std::numeric_limits<int>::max());
  cmd->add_option("--out", args->out, "calibration file to write (default: the user's, see below)");
  add_numbers_option(*cmd, "--scene-a", args->scene_a, 3, "scene position of mark A, X Y Z cm", -kMaxSceneCm, kMaxSceneCm);
  add_numbers_option(*cmd, "--scene-b", args->scene_b, 3, "scene position of mark B, X Y Z cm", -kMaxSceneCm, kMaxSceneCm);
  add_numbers_option(*cmd, "--receiver-offset", args->receiver_offset, 3,
                     "from the receiver to the vessel's centre C, in the vessel's frame (X Y Z cm, y up): where the "
                     "receiver sits on the cup, so the virtual cup turns about its own centre",
                     -kMaxSceneCm, kMaxSceneCm);
  add_number_option(*cmd, "--gain", args->gain, "fixed gain (> 0) instead of the marks' distance ratio", 0, 1000);
  add_number_option(*cmd, "--measure", args->measure, "seconds of records averaged per step", 0, 10);
  add_number_option(*cmd, "--silence", args->silence, "seconds without a valid record before giving up", 0, 3600);
  add_read_option(
      *cmd, "--screen-size",
      [args](const std::string& s) { parse_screen_size(s, "--screen-size", args->screen_width_cm, args->screen_height_cm); },
      "the picture's size as shown on this station's screen, WxH cm, saved for --stereo", "WxH", "53.1x29.9");
  add_number_option(*cmd, "--viewing-distance", args->viewing_distance_cm,
                    "the trainee's eyes' distance from the screen, cm, saved for --stereo", 10, 1000);
  cmd->add_flag("--json", args->json, "print the calibration as one JSON object");
  cmd->callback([args, &selected] { selected.run = [args] { return run_calibrate(*args); }; });
}

}  // namespace pourlab::app
