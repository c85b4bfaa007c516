// The calibration file: JSON, written by `pourlab calibrate`, read by the tracker input.
// A missing user file falls back to the default shipped in assets/calibration/.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include <nlohmann/json.hpp>

#include "core/angles.hpp"
#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "core/text_quote.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

std::string to_json(const Calibration& c) {
  using nlohmann::json;
  json j;
  j["format"] = "pourlab-calibration";
  j["version"] = 1;
  json axes = json::array();
  for (int r = 0; r < 3; ++r) axes.push_back({c.axes(r, 0), c.axes(r, 1), c.axes(r, 2)});
  j["axes"] = axes;
  j["yaw_deg"] = c.yaw * 180 / kPi;
  j["gain"] = c.gain;
  j["tracker_origin_cm"] = {c.tracker_origin.x(), c.tracker_origin.y(), c.tracker_origin.z()};
  j["scene_origin_cm"] = {c.scene_origin.x(), c.scene_origin.y(), c.scene_origin.z()};
  j["receiver_offset_cm"] = {c.receiver_offset.x(), c.receiver_offset.y(), c.receiver_offset.z()};
  j["level_quaternion"] = {c.level.w(), c.level.x(), c.level.y(), c.level.z()};
  j["screen_size_cm"] = {c.screen_width_cm, c.screen_height_cm};
  j["viewing_distance_cm"] = c.viewing_distance_cm;
  if (c.head_rest) j["head_rest_cm"] = {c.head_rest->x(), c.head_rest->y(), c.head_rest->z()};
  return j.dump(2) + "\n";
}

Calibration calibration_from_json(std::string_view text, const std::string& where) {
  using nlohmann::json;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(at(where, "not valid JSON (byte " + std::to_string(e.byte) + ")"));
  } catch (const json::out_of_range&) {  // 1e999: valid JSON, but no double
    throw InputError(at(where, "holds a number too large for a double (over 1.8e308)"));
  }
  if (!j.is_object() || j.value("format", "") != "pourlab-calibration")
    throw InputError(at(where, "not a calibration file (expected \"format\": \"pourlab-calibration\")"));
  if (j.value("version", 0) != 1) throw InputError(at(where, "unknown calibration version; expected 1"));
  const auto number = [&](const json& v, const std::string& name) {
    if (!v.is_number()) throw InputError(at(where, "'" + name + "' must be a number"));
    return v.get<double>();
  };
  const auto field = [&](const std::string& name) -> const json& {
    if (!j.contains(name)) throw InputError(at(where, "missing '" + name + "'"));
    return j.at(name);
  };
  const auto vector = [&](const std::string& name, std::size_t n) {
    const json& v = field(name);
    if (!v.is_array() || v.size() != n)
      throw InputError(at(where, "'" + name + "' must be an array of " + std::to_string(n) + " numbers"));
    std::vector<double> out;
    for (const auto& x : v) out.push_back(number(x, name));
    return out;
  };
  Calibration c;
  const json& axes = field("axes");
  if (!axes.is_array() || axes.size() != 3) throw InputError(at(where, "'axes' must be 3 rows of 3 numbers"));
  for (int r = 0; r < 3; ++r) {
    if (!axes[r].is_array() || axes[r].size() != 3) throw InputError(at(where, "'axes' must be 3 rows of 3 numbers"));
    for (int k = 0; k < 3; ++k) c.axes(r, k) = number(axes[r][k], "axes");
  }
  c.yaw = number(field("yaw_deg"), "yaw_deg") * kPi / 180;
  c.gain = number(field("gain"), "gain");
  const auto t = vector("tracker_origin_cm", 3), s = vector("scene_origin_cm", 3), q = vector("level_quaternion", 4);
  c.tracker_origin = {t[0], t[1], t[2]};
  c.scene_origin = {s[0], s[1], s[2]};
  c.level = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  if (j.contains("receiver_offset_cm")) {  // optional: files from before it mean zero
    const auto o = vector("receiver_offset_cm", 3);
    c.receiver_offset = {o[0], o[1], o[2]};
  }
  // Optional, for stereo and the head-coupled view: files from before them mean the defaults.
  if (j.contains("screen_size_cm")) {
    const auto sz = vector("screen_size_cm", 2);
    c.screen_width_cm = sz[0];
    c.screen_height_cm = sz[1];
  }
  if (j.contains("viewing_distance_cm")) c.viewing_distance_cm = number(j.at("viewing_distance_cm"), "viewing_distance_cm");
  if (j.contains("head_rest_cm")) {
    const auto h = vector("head_rest_cm", 3);
    c.head_rest = Eigen::Vector3d(h[0], h[1], h[2]);
  }
  try {
    validate(c);
  } catch (const InputError& e) {
    // validate() names the calibration in general; name the file instead.
    const std::string m = e.what();
    throw InputError(at(where, m.substr(m.find(": ") + 2)));
  }
  c.level.normalize();
  return c;
}

Calibration load_calibration(const std::string& path) {
  // A regular file under a cap (core/file_io.hpp): never /dev/zero read forever, nor a FIFO.
  return calibration_from_json(read_file(path, kMaxSmallFileBytes, "calibration file"), escaped(path, 200));
}

void save_calibration(const Calibration& c, const std::string& path) {
  validate(c);
  const auto folder = std::filesystem::path(path).parent_path();
  std::error_code ignored;
  if (!folder.empty()) std::filesystem::create_directories(folder, ignored);
  // Through a temporary file renamed over a regular file only; every write checked.
  write_file_atomically(path, to_json(c), "calibration file");
}


std::string user_calibration_path(Device device) {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  const std::string base = xdg && *xdg ? std::string(xdg) : std::string(home && *home ? home : ".") + "/.config";
  return base + (device == Device::opentrack ? "/pourlab/calibration-opentrack.json" : "/pourlab/calibration.json");
}

std::string shipped_calibration_path(const std::string& root, Device device) {
  return root + (device == Device::opentrack ? "/assets/calibration/opentrack.json" : "/assets/calibration/default.json");
}

Calibration load_calibration_or_default(const std::string& path, const std::string& root, std::string* from,
                                        Device device) {
  std::string chosen = path;
  if (chosen.empty()) {
    chosen = user_calibration_path(device);
    if (!std::filesystem::exists(chosen)) chosen = shipped_calibration_path(root, device);
  }
  if (from) *from = chosen;
  return load_calibration(chosen);
}

}  // namespace pourlab::tracker
