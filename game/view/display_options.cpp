// The display options shared by `pourlab play` and `pourlab replay`, validated where they
// are parsed so a bad value is one clear line and exit code 2 (CLI11's ValidationError).
#include <charconv>
#include <string>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "view/view.hpp"

namespace pourlab::view {

namespace {
constexpr int kMinSide = 16;
constexpr int kMaxSide = 8192;

bool parse_int(std::string_view s, int& out) {
  if (s.empty()) return false;
  const auto* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc{} && r.ptr == end;
}
}  // namespace

void parse_size(std::string_view text, int& width, int& height) {
  const auto x = text.find('x');
  int w = 0, h = 0;
  if (x == std::string_view::npos || !parse_int(text.substr(0, x), w) ||
      !parse_int(text.substr(x + 1), h)) {
    throw InputError("--size: " + quote(text) + " is not WxH (e.g. 1280x720)");
  }
  if (w < kMinSide || h < kMinSide || w > kMaxSide || h > kMaxSide) {
    throw InputError("--size: " + quote(text) + " is out of range (each side " +
                     std::to_string(kMinSide) + ".." + std::to_string(kMaxSide) + ")");
  }
  width = w;
  height = h;
}

void add_display_options(CLI::App& command, DisplayOptions& options) {
  const std::map<std::string, DisplayMode> modes{{"auto", DisplayMode::automatic},
                                                 {"window", DisplayMode::window},
                                                 {"offscreen", DisplayMode::offscreen}};
  command.add_option("--display", options.mode, "where pictures go: auto|window|offscreen")
      ->transform(CLI::CheckedTransformer(modes, CLI::ignore_case))
      ->default_str("auto");
  command.add_option("--snapshot", options.snapshot, "write the last frame to FILE.png");
  command.add_option("--frames-dir", options.frames_dir,
                     "write every K-th frame as DIR/frame_NNNNNN.png");
  command.add_option("--every", options.every, "with --frames-dir: keep every K-th frame")
      ->check(CLI::Range(1, 1000000))
      ->default_val(1);
  command
      .add_option_function<std::string>(
          "--size",
          [&options](const std::string& s) {
            try {
              parse_size(s, options.width, options.height);
            } catch (const InputError& e) {
              throw CLI::ValidationError(e.what());
            }
          },
          "picture size WxH (default 1280x720)")
      ->type_name("WxH");
  command.add_option("--video", options.video,
                     "write the frames to FILE.mp4 through ffmpeg (must be installed)");
  command.add_flag("--antialias", options.antialias,
                   "smooth every edge (4x multisampling; about 3x the drawing time, so off by default: rims "
                   "and marks are smooth without it)");
  // A callback over the name, not CLI11's CheckedTransformer: that would take "1" (the
  // enum's number) too.
  command
      .add_option_function<std::string>(
          "--liquid-look",
          [&options](const std::string& s) {
            if (s == "fluid") options.liquid_look = render::LiquidLook::fluid;
            else if (s == "beads") options.liquid_look = render::LiquidLook::beads;
            else throw CLI::ValidationError("--liquid-look: " + quote(s) + " is not fluid or beads");
          },
          "how falling liquid is drawn: fluid (one glossy surface, the default) | beads (a sphere per particle). "
          "Never changes a result")
      ->type_name("fluid|beads");
  command.add_option("--max-fps", options.max_fps,
                     "a window's frames per second at most: vsync when the driver gives it, else a sleep-based cap; "
                     "0 = uncapped (tests). Never changes a result")
      ->check(CLI::Range(0, 1000))
      ->default_val(60);
}

}  // namespace pourlab::view
