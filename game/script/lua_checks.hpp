#pragma once
// Argument checks for the bindings (wrap_*.cpp): each reads one argument or table field and
// raises a Lua error naming the function, the argument and what was wrong, at the script's
// line:
//   scripts/tasks/x.lua:7: scene:add_vessel: argument 2 'shape' must be a string, got nil
//   scripts/tasks/x.lua:9: scene:set_pour_model: invalid pour model 'x', expected one of: instant, weir
// Argument numbers are Lua stack indices, so for a method (`scene:f(a)`) self is argument 1.
// Numbers must be numbers (no string coercion) and finite: a NaN never enters the engine.
//
// Lua is compiled as C++ here, so a raised error unwinds through the binding as a C++
// exception and the binding's destructors run; never `catch (...)` around these.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <lua.hpp>

namespace pourlab::script {

/// The type of the value at idx for messages: "nil", "number", ..., or a userdata's __name.
std::string type_name(lua_State* L, int idx);

/// Raises "where: fn: message" where `where` is the script's current position. Never returns.
[[noreturn]] void raise(lua_State* L, std::string_view fn, std::string_view message);
/// "fn: argument N 'name' must be EXPECTED, got TYPE".
[[noreturn]] void arg_error(lua_State* L, const char* fn, int arg, const char* name,
                            std::string_view expected);

double check_number(lua_State* L, const char* fn, int arg, const char* name);
/// A number in [lo, hi]: "... must be between lo and hi, got x".
double check_number_in(lua_State* L, const char* fn, int arg, const char* name, double lo,
                       double hi);
lua_Integer check_integer(lua_State* L, const char* fn, int arg, const char* name);
bool check_boolean(lua_State* L, const char* fn, int arg, const char* name);
std::string check_string(lua_State* L, const char* fn, int arg, const char* name);
void check_table(lua_State* L, const char* fn, int arg, const char* name);
void check_function(lua_State* L, const char* fn, int arg, const char* name);
/// nil or absent gives `fallback`.
double opt_number(lua_State* L, const char* fn, int arg, const char* name, double fallback);
bool opt_boolean(lua_State* L, const char* fn, int arg, const char* name, bool fallback);
std::string opt_string(lua_State* L, const char* fn, int arg, const char* name,
                       std::string_view fallback);

/// A string that must be one of `choices`; returns its index. Raises
/// "fn: invalid WHAT 'x', expected one of: a, b" (`what` e.g. "pour model").
std::size_t check_choice(lua_State* L, const char* fn, int arg, const char* what,
                         std::initializer_list<std::string_view> choices);
/// The message text alone, for C++ code that validates strings itself.
std::string invalid_choice(std::string_view what, std::string_view value,
                           std::span<const std::string_view> choices);

/// A table argument holding exactly `n` numbers {a, b, c} (n = 0: any length).
std::vector<double> check_number_array(lua_State* L, const char* fn, int arg,
                                       const char* name, std::size_t n = 0);

// Fields of a table argument (the table at stack index `table`). A missing field gives the
// fallback when there is one and otherwise "fn: field 'key' of argument N must be a number,
// got nil". Fields are read with lua_getfield (metamethods run, under the budget).
double field_number(lua_State* L, const char* fn, int table, const char* key);
double field_number(lua_State* L, const char* fn, int table, const char* key, double fallback);
std::string field_string(lua_State* L, const char* fn, int table, const char* key);
std::string field_string(lua_State* L, const char* fn, int table, const char* key,
                         std::string_view fallback);
bool field_boolean(lua_State* L, const char* fn, int table, const char* key, bool fallback);
/// Pushes the field's value and returns its Lua type (LUA_TNIL when absent); pop it yourself.
int push_field(lua_State* L, int table, const char* key);

// Pushing results.
void set_field(lua_State* L, int table, const char* key, double value);
void set_field(lua_State* L, int table, const char* key, lua_Integer value);
void set_field(lua_State* L, int table, const char* key, int value);
void set_field(lua_State* L, int table, const char* key, bool value);
void set_field(lua_State* L, int table, const char* key, std::string_view value);
void set_field(lua_State* L, int table, const char* key, const char* value);
/// Pushes {values...} as an array.
void push_number_array(lua_State* L, std::span<const double> values);
/// Pushes {key = value, ...} of numbers.
void push_number_record(lua_State* L,
                        std::initializer_list<std::pair<const char*, double>> fields);

/// Runs body(L) -- a binding's work -- and turns a C++ exception (InputError from the engine,
/// std::bad_alloc, ...) into a Lua error at the script's line, raised after the catch block
/// so that nothing is unwinding when Lua takes over. Lua errors raised inside body pass
/// through untouched (they are not std::exception).
///   static int l_add_vessel(lua_State* L) {
///     return guarded(L, "scene:add_vessel", [&] { ...; return 1; });
///   }
template <class Body>
int guarded(lua_State* L, const char* fn, Body&& body) {
  std::string message;
  try {
    return body();
  } catch (const std::exception& e) {
    message = e.what();
  }
  raise(L, fn, message);
}

}  // namespace pourlab::script
