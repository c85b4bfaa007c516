#pragma once
// An instructor's settings for a station (issue 22): what the trainee may see and do.
// `pourlab play --settings FILE` reads them from a JSON object, and flags set them too
// (a flag wins over the file):
//
//   { "hide_volumes": true,    // --hide-volumes: the HUD shows no exact volume, only the marks
//     "allow_pause": false,    // --no-pause: space does not pause an exercise
//     "max_attempts": 3 }      // --max-attempts N: attempts per exercise (0 = no limit)
//
// An unknown key, a value of the wrong type or out of range, a file that is not a JSON
// object: InputError "FILE: key 'KEY': ..." (exit 2), before anything is played.
#include <filesystem>
#include <string>
#include <vector>

#include "render/render.hpp"
#include "view/view.hpp"

namespace pourlab::app {

struct InstructorSettings {
  bool hide_volumes = false;
  bool allow_pause = true;
  int max_attempts = 0;  // 0 = no limit; at most kMaxAttemptsLimit
};

inline constexpr int kMaxAttemptsLimit = 1000;

/// Reads a settings file (JSON, at most 64 KiB). Throws InputError naming the file and key.
InstructorSettings load_settings(const std::filesystem::path& file);
/// The same from the file's text; `name` is the file's name in messages.
InstructorSettings parse_settings(const std::string& text, const std::string& name);

/// HUD lines with every volume figure ("153 cc", "40.5 ml") shown as "-- cc" except the
/// marks' own volumes: what real glassware shows.
std::vector<std::string> hide_volumes(const std::vector<std::string>& lines, const std::vector<view::Mark>& marks);

/// The result card under hidden volumes: every cc/ml figure of its paragraphs, table, hints
/// and notes shown as "--" except the marks' own ("-- cc over the 200 cc mark" keeps how far
/// in words and the mark); the pour curve keeps its mark but loses its volume scale; a note
/// says why, in `language`.
void hide_card_volumes(render::Card& card, const std::vector<view::Mark>& marks, const std::string& language);

}  // namespace pourlab::app
