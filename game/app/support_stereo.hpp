#pragma once
// The stereo options of `pourlab play` and `pourlab replay` (docs/rendering.md, "Stereo"):
// the mode and the eye separation on the command line, the screen's size and the viewing
// distance from the station's calibration file (saved by `pourlab calibrate`), which flags
// override. A bad value is one line naming the option or the file, exit 2.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "render/render.hpp"

namespace pourlab::app {

struct StereoArgs {
  render::StereoMode mode = render::StereoMode::off;
  double eye_separation_cm = 6.3;
  std::optional<double> screen_width_cm, screen_height_cm, viewing_distance_cm;  // flags over the file
  std::string calibration;  // --calibration FILE; empty = the user's, else the shipped default
  int head_station = 0;     // --head-station N: the tracker station on the trainee's head; 0 = none
};

/// Adds --stereo, --eye-separation, --screen-size, --viewing-distance, --calibration and
/// --head-station.
void add_stereo_options(CLI::App& command, StereoArgs& args);

/// "anaglyph", "side-by-side", "off"; throws InputError naming `what` and the value otherwise.
render::StereoMode parse_stereo_mode(const std::string& text, const std::string& what);
/// "53.1x29.9" (cm): a picture's width and height as shown, each 5..1000 cm; throws
/// InputError naming `what` otherwise.
void parse_screen_size(const std::string& text, const std::string& what, double& width, double& height);

/// The viewer for a session: the mode and separation from the flags, the screen and the
/// distance from the flags, else the calibration file (when stereo or a head station is
/// asked for; `data_root` holds the shipped default). Throws InputError naming a bad file.
render::StereoView resolve_stereo(const StereoArgs& args, const std::string& data_root);

}  // namespace pourlab::app
