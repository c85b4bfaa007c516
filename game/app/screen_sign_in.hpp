#pragma once
// The sign-in screen (issue 15, "in the window"): with training records on and no --trainee,
// the trainee picks their name from the records' list (up / down, Enter) or types a new one
// (any Unicode; records/trainee_name.hpp's rules, its problem shown on screen). esc leaves.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "view/view.hpp"

namespace pourlab::app {

/// The name chosen or typed, or nullopt when the trainee left (esc, or the window closed).
std::optional<std::string> sign_in_screen(view::Display& display, const std::vector<std::string>& trainees,
                                          std::chrono::milliseconds frame, const std::string& language = "en");

/// `text` less its last `count` characters (UTF-8 code points, not bytes).
std::string erase_characters(std::string text, int count);

}  // namespace pourlab::app
