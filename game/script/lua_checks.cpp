// Argument checks for the bindings (lua_checks.hpp). Every message has the shape
// "fn: argument N 'name' must be EXPECTED, got TYPE" and is raised at the script's position.
#include "script/lua_checks.hpp"

#include <cmath>
#include <sstream>

namespace pourlab::script {

namespace {

std::string number_text(double x) {
  if (std::isnan(x)) return "nan";  // not "-nan": the sign of a NaN means nothing
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

// What the value at idx is, for "got ...": the type, with the value for numbers that were
// rejected for being out of range or not finite.
std::string got(lua_State* L, int idx) { return type_name(L, idx); }

[[noreturn]] void field_error(lua_State* L, const char* fn, int table, const char* key,
                              std::string_view expected) {
  // The field's value is on top of the stack.
  std::string msg = std::string("field '") + key + "' of argument " + std::to_string(table) +
                    " must be " + std::string(expected) + ", got " + got(L, -1);
  raise(L, fn, msg);
}

double finite_or_error(lua_State* L, const char* fn, int arg, const char* name) {
  if (lua_type(L, arg) != LUA_TNUMBER) arg_error(L, fn, arg, name, "a number");
  const double x = lua_tonumber(L, arg);
  if (!std::isfinite(x))
    raise(L, fn, "argument " + std::to_string(arg) + " '" + name +
                     "' must be a finite number, got " + number_text(x));
  return x;
}

}  // namespace

std::string type_name(lua_State* L, int idx) {
  if (lua_type(L, idx) == LUA_TUSERDATA && luaL_getmetafield(L, idx, "__name") != LUA_TNIL) {
    std::string name = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "userdata";
    lua_pop(L, 1);
    return name;
  }
  return luaL_typename(L, idx);
}

void raise(lua_State* L, std::string_view fn, std::string_view message) {
  luaL_where(L, 1);  // "chunk:line: " of the Lua code that called the binding
  std::string text;
  if (!fn.empty()) {
    text.append(fn);
    text += ": ";
  }
  text.append(message);
  lua_pushlstring(L, text.data(), text.size());
  lua_concat(L, 2);
  // Lua is C++ here: lua_error throws, so `text` is destroyed on the way out.
  lua_error(L);
  __builtin_unreachable();
}

void arg_error(lua_State* L, const char* fn, int arg, const char* name,
               std::string_view expected) {
  raise(L, fn, "argument " + std::to_string(arg) + " '" + name + "' must be " +
                   std::string(expected) + ", got " + got(L, arg));
}

double check_number(lua_State* L, const char* fn, int arg, const char* name) {
  return finite_or_error(L, fn, arg, name);
}

double check_number_in(lua_State* L, const char* fn, int arg, const char* name, double lo,
                       double hi) {
  const double x = finite_or_error(L, fn, arg, name);
  if (x < lo || x > hi)
    raise(L, fn, "argument " + std::to_string(arg) + " '" + name + "' must be between " +
                     number_text(lo) + " and " + number_text(hi) + ", got " + number_text(x));
  return x;
}

lua_Integer check_integer(lua_State* L, const char* fn, int arg, const char* name) {
  int ok = 0;
  const lua_Integer v = lua_tointegerx(L, arg, &ok);
  if (lua_type(L, arg) != LUA_TNUMBER || !ok) arg_error(L, fn, arg, name, "an integer");
  return v;
}

bool check_boolean(lua_State* L, const char* fn, int arg, const char* name) {
  if (lua_type(L, arg) != LUA_TBOOLEAN) arg_error(L, fn, arg, name, "a boolean");
  return lua_toboolean(L, arg) != 0;
}

std::string check_string(lua_State* L, const char* fn, int arg, const char* name) {
  if (lua_type(L, arg) != LUA_TSTRING) arg_error(L, fn, arg, name, "a string");
  std::size_t len = 0;
  const char* s = lua_tolstring(L, arg, &len);
  return std::string(s, len);
}

void check_table(lua_State* L, const char* fn, int arg, const char* name) {
  if (lua_type(L, arg) != LUA_TTABLE) arg_error(L, fn, arg, name, "a table");
}

void check_function(lua_State* L, const char* fn, int arg, const char* name) {
  if (lua_type(L, arg) != LUA_TFUNCTION) arg_error(L, fn, arg, name, "a function");
}

double opt_number(lua_State* L, const char* fn, int arg, const char* name, double fallback) {
  return lua_isnoneornil(L, arg) ? fallback : check_number(L, fn, arg, name);
}

bool opt_boolean(lua_State* L, const char* fn, int arg, const char* name, bool fallback) {
  return lua_isnoneornil(L, arg) ? fallback : check_boolean(L, fn, arg, name);
}

std::string opt_string(lua_State* L, const char* fn, int arg, const char* name,
                       std::string_view fallback) {
  return lua_isnoneornil(L, arg) ? std::string(fallback) : check_string(L, fn, arg, name);
}

std::string invalid_choice(std::string_view what, std::string_view value,
                           std::span<const std::string_view> choices) {
  std::string msg = "invalid " + std::string(what) + " '" + std::string(value) +
                    "', expected one of: ";
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) msg += ", ";
    msg.append(choices[i]);
  }
  return msg;
}

std::size_t check_choice(lua_State* L, const char* fn, int arg, const char* what,
                         std::initializer_list<std::string_view> choices) {
  const std::string value = check_string(L, fn, arg, what);
  std::size_t i = 0;
  for (std::string_view c : choices) {
    if (c == value) return i;
    ++i;
  }
  raise(L, fn, invalid_choice(what, value, std::span(choices.begin(), choices.size())));
}

std::vector<double> check_number_array(lua_State* L, const char* fn, int arg,
                                       const char* name, std::size_t n) {
  if (lua_type(L, arg) != LUA_TTABLE)
    arg_error(L, fn, arg, name,
              n > 0 ? "a table of " + std::to_string(n) + " numbers" : "a table of numbers");
  const std::size_t len = lua_rawlen(L, arg);
  if (n > 0 && len != n)
    raise(L, fn, "argument " + std::to_string(arg) + " '" + name + "' must hold " +
                     std::to_string(n) + " numbers, got " + std::to_string(len));
  std::vector<double> out;
  out.reserve(len);
  for (std::size_t i = 1; i <= len; ++i) {
    lua_rawgeti(L, arg, static_cast<lua_Integer>(i));
    const bool ok = lua_type(L, -1) == LUA_TNUMBER && std::isfinite(lua_tonumber(L, -1));
    if (!ok)
      raise(L, fn, "element " + std::to_string(i) + " of argument " + std::to_string(arg) +
                       " '" + name + "' must be a finite number, got " + got(L, -1));
    out.push_back(lua_tonumber(L, -1));
    lua_pop(L, 1);
  }
  return out;
}

int push_field(lua_State* L, int table, const char* key) {
  return lua_getfield(L, table, key);
}

double field_number(lua_State* L, const char* fn, int table, const char* key) {
  table = lua_absindex(L, table);
  lua_getfield(L, table, key);
  if (lua_type(L, -1) != LUA_TNUMBER || !std::isfinite(lua_tonumber(L, -1)))
    field_error(L, fn, table, key, "a finite number");
  const double x = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return x;
}

double field_number(lua_State* L, const char* fn, int table, const char* key,
                    double fallback) {
  table = lua_absindex(L, table);
  const bool absent = lua_getfield(L, table, key) == LUA_TNIL;
  lua_pop(L, 1);
  return absent ? fallback : field_number(L, fn, table, key);
}

std::string field_string(lua_State* L, const char* fn, int table, const char* key) {
  table = lua_absindex(L, table);
  if (lua_getfield(L, table, key) != LUA_TSTRING) field_error(L, fn, table, key, "a string");
  std::size_t len = 0;
  const char* s = lua_tolstring(L, -1, &len);
  std::string out(s, len);
  lua_pop(L, 1);
  return out;
}

std::string field_string(lua_State* L, const char* fn, int table, const char* key,
                         std::string_view fallback) {
  table = lua_absindex(L, table);
  const bool absent = lua_getfield(L, table, key) == LUA_TNIL;
  lua_pop(L, 1);
  return absent ? std::string(fallback) : field_string(L, fn, table, key);
}

bool field_boolean(lua_State* L, const char* fn, int table, const char* key, bool fallback) {
  table = lua_absindex(L, table);
  const int t = lua_getfield(L, table, key);
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    return fallback;
  }
  if (t != LUA_TBOOLEAN) field_error(L, fn, table, key, "a boolean");
  const bool b = lua_toboolean(L, -1) != 0;
  lua_pop(L, 1);
  return b;
}

void set_field(lua_State* L, int table, const char* key, double value) {
  table = lua_absindex(L, table);
  lua_pushnumber(L, value);
  lua_setfield(L, table, key);
}
void set_field(lua_State* L, int table, const char* key, lua_Integer value) {
  table = lua_absindex(L, table);
  lua_pushinteger(L, value);
  lua_setfield(L, table, key);
}
void set_field(lua_State* L, int table, const char* key, int value) {
  set_field(L, table, key, static_cast<lua_Integer>(value));
}
void set_field(lua_State* L, int table, const char* key, bool value) {
  table = lua_absindex(L, table);
  lua_pushboolean(L, value ? 1 : 0);
  lua_setfield(L, table, key);
}
void set_field(lua_State* L, int table, const char* key, std::string_view value) {
  table = lua_absindex(L, table);
  lua_pushlstring(L, value.data(), value.size());
  lua_setfield(L, table, key);
}
void set_field(lua_State* L, int table, const char* key, const char* value) {
  set_field(L, table, key, std::string_view(value));
}

void push_number_array(lua_State* L, std::span<const double> values) {
  lua_createtable(L, static_cast<int>(values.size()), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    lua_pushnumber(L, values[i]);
    lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
  }
}

void push_number_record(lua_State* L,
                        std::initializer_list<std::pair<const char*, double>> fields) {
  lua_createtable(L, 0, static_cast<int>(fields.size()));
  for (const auto& [key, value] : fields) {
    lua_pushnumber(L, value);
    lua_setfield(L, -2, key);
  }
}

}  // namespace pourlab::script
