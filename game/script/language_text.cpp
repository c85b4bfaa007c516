#include "script/language_text.hpp"

#include "core/text_quote.hpp"
#include "script/lua_checks.hpp"

namespace pourlab::script {

bool is_language_code(std::string_view code) {
  if (code.size() < 2 || code.size() > 3) return false;
  for (char c : code)
    if (c < 'a' || c > 'z') return false;
  return true;
}

std::optional<std::string> language_text(lua_State* L, int idx, std::string_view language, std::string& problem) {
  problem.clear();
  const int type = lua_type(L, idx);
  if (type == LUA_TNIL) return std::nullopt;
  if (type == LUA_TSTRING) return std::string(lua_tostring(L, idx));
  if (type != LUA_TTABLE) {
    problem = "must be a string or a table of languages {en = ..., ja = ...} (it is a " + type_name(L, idx) + ")";
    return std::nullopt;
  }
  const int t = lua_absindex(L, idx);
  std::optional<std::string> english, chosen;
  lua_pushnil(L);
  while (lua_next(L, t) != 0) {  // Stack: key, value
    if (lua_type(L, -2) != LUA_TSTRING || !is_language_code(lua_tostring(L, -2))) {
      const std::string key = lua_type(L, -2) == LUA_TSTRING ? quote(lua_tostring(L, -2)) : type_name(L, -2);
      lua_pop(L, 2);
      problem = "has the key " + key + ": a table of languages maps language codes (en, ja) to strings";
      return std::nullopt;
    }
    const std::string code = lua_tostring(L, -2);
    if (lua_type(L, -1) != LUA_TSTRING) {
      problem = "has '" + code + "' = a " + type_name(L, -1) + ": each language's text must be a string";
      lua_pop(L, 2);
      return std::nullopt;
    }
    if (code == "en") english = lua_tostring(L, -1);
    if (code == language) chosen = lua_tostring(L, -1);
    lua_pop(L, 1);  // Stack: key
  }
  if (!english) {
    problem = "is a table of languages without 'en' (English is what every other language falls back to)";
    return std::nullopt;
  }
  return chosen ? chosen : english;
}

}  // namespace pourlab::script
