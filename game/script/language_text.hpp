#pragma once
// A task's words for the trainee in more than one language: its title, brief, pass rule,
// breakdown items and messages may each be a string or a table of languages,
//   title = {en = "Catch the stream", ja = "流れを受ける"},
// of which the session shows the one in its language (`pourlab play --lang ja`), else the
// English one. Every table needs `en`, so there is always something to fall back to.
#include <optional>
#include <string>
#include <string_view>

#include <lua.hpp>

namespace pourlab::script {

/// A language code as tables and --lang write it: two or three lowercase letters (en, ja, fil).
bool is_language_code(std::string_view code);

/// The text at stack index `idx` (a string, or a table of languages) in `language`, falling
/// back to `en`. nullopt for nil. On a bad value throws nothing: returns nullopt and sets
/// `problem` to what is wrong, worded to follow the value's name ("'title' " + problem):
/// "must be a string or a table of languages {en = ..., ja = ...} (it is a number)", "is a
/// table of languages without 'en' ...", "has the key 1 ...", "has 'ja' = a number ...".
std::optional<std::string> language_text(lua_State* L, int idx, std::string_view language, std::string& problem);

}  // namespace pourlab::script
