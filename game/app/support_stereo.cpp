// The stereo options (support_stereo.hpp).
#include "app/support_stereo.hpp"

#include "app/support_numbers.hpp"
#include "core/errors.hpp"
#include "core/strict_number.hpp"
#include "core/text_quote.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::app {

render::StereoMode parse_stereo_mode(const std::string& text, const std::string& what) {
  if (text == "off") return render::StereoMode::off;
  if (text == "anaglyph") return render::StereoMode::anaglyph;
  if (text == "side-by-side") return render::StereoMode::side_by_side;
  throw InputError(what + ": " + quote(text) + " is not a stereo mode; expected anaglyph, side-by-side or off");
}

void parse_screen_size(const std::string& text, const std::string& what, double& width, double& height) {
  const auto x = text.find('x');
  if (x == std::string::npos)
    throw InputError(what + ": " + quote(text) + " is not WxH in cm (the picture as shown, e.g. 53.1x29.9)");
  width = parse_double_in(text.substr(0, x), what + " width", 5, 1000);
  height = parse_double_in(text.substr(x + 1), what + " height", 5, 1000);
}

void add_stereo_options(CLI::App& cmd, StereoArgs& a) {
  add_read_option(
      cmd, "--stereo", [&a](const std::string& s) { a.mode = parse_stereo_mode(s, "--stereo"); },
      "Stereo viewing: anaglyph (red/cyan glasses, red on the left eye), side-by-side (each eye in half the width, "
      "for a 3D display) or off (docs/rendering.md, \"Stereo\")",
      "MODE", "off");
  add_number_option(cmd, "--eye-separation", a.eye_separation_cm,
                    "With --stereo: the distance between the trainee's pupils, cm (default 6.3, an adult's mean)", 0, 20);
  add_read_option(
      cmd, "--screen-size",
      [&a](const std::string& s) {
        double w = 0, h = 0;
        parse_screen_size(s, "--screen-size", w, h);
        a.screen_width_cm = w;
        a.screen_height_cm = h;
      },
      "With --stereo: the picture's size as shown, WxH cm (default: the calibration file's, else 53.1x29.9)", "WxH", "");
  add_number_option(cmd, "--viewing-distance", a.viewing_distance_cm,
                    "With --stereo: the eyes' distance from the screen, cm (default: the calibration file's, else 60)", 10,
                    1000);
  cmd.add_option("--calibration", a.calibration,
                 "The calibration file the screen's size and the viewing distance come from (default: the user's, "
                 "docs/tracker.md, else the shipped one)");
  add_whole_option(cmd, "--head-station", a.head_station,
                   "With --input tracker:PORT: the tracker station on the trainee's head, for the head-coupled view "
                   "(the eyes follow the head; 0 = none)",
                   0, 4);
}

render::StereoView resolve_stereo(const StereoArgs& a, const std::string& data_root) {
  render::StereoView v;
  v.mode = a.mode;
  v.eye_separation_cm = a.eye_separation_cm;
  const bool needs_screen = a.mode != render::StereoMode::off || a.head_station != 0;
  const bool all_given = a.screen_width_cm && a.viewing_distance_cm;
  // A --calibration given is read even when nothing here needs it: a missing or broken file
  // named on the command line must not pass in silence (the flag would seem to work).
  if ((needs_screen && !all_given) || !a.calibration.empty()) {
    const tracker::Calibration c = tracker::load_calibration_or_default(a.calibration, data_root);
    v.screen_width_cm = c.screen_width_cm;
    v.screen_height_cm = c.screen_height_cm;
    v.viewing_distance_cm = c.viewing_distance_cm;
  }
  if (a.screen_width_cm) v.screen_width_cm = *a.screen_width_cm;
  if (a.screen_height_cm) v.screen_height_cm = *a.screen_height_cm;
  if (a.viewing_distance_cm) v.viewing_distance_cm = *a.viewing_distance_cm;
  return v;
}

}  // namespace pourlab::app
