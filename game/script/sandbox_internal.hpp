#pragma once
// Private to the sandbox (sandbox*.cpp): the parts of the Sandbox its own C functions need,
// and the installers of its guarded libraries. Bindings use sandbox.hpp only.
#include <cstdint>
#include <string>
#include <string_view>

#include <lua.hpp>

#include "script/sandbox.hpp"

namespace pourlab::script {

// The count hook fires every kHookEvery VM instructions; each firing adds that many to the
// budget. A small interval stops a runaway sooner; a large one costs less.
inline constexpr int kHookEvery = 1000;
// Every byte a call allocates also costs 1/kBytesPerInstruction of an instruction, so that
// work done inside C functions and VM string operations (which allocate as they go) counts
// against the time budget as well.
inline constexpr std::size_t kBytesPerInstruction = 64;
// Memory allowed over the cap once the cap was broken, so that unwinding and building the
// error message can still allocate; the hook stops the script within one instruction.
inline constexpr std::size_t kMemoryHeadroom = 1u << 20;

struct Location {
  std::string file;  // short_src, e.g. scripts/tasks/x.lua
  int line = 0;
};

struct Sandbox::Hooks {
  static void* alloc(Sandbox& box, void* ptr, std::size_t osize, std::size_t nsize);
  static void count_hook(lua_State* L, lua_Debug* ar);
  static int message_handler(lua_State* L);
  static bool aborting(const Sandbox& box) { return box.violation_.has_value(); }
  /// Re-raises the recorded violation (pcall in the script may not swallow it).
  [[noreturn]] static void raise_again(lua_State* L);
  /// Passes a print()/warn() line on, prefixed "file:line: " where the script called it.
  static void print(Sandbox& box, const Location& where, std::string_view line);
  static std::uint64_t random_bits(Sandbox& box);
  /// False when the engine gave no seed hook.
  static bool random_seed(Sandbox& box, std::uint64_t seed);
  /// Remembers a chunk's whole name (see full_chunk_name).
  static void loaded(Sandbox& box, std::string name) { box.chunk_names_.push_back(std::move(name)); }
};

/// The innermost Lua function at or above `level`: where the script is.
Location script_location(lua_State* L, int level);
/// "stack traceback:\n\t..." from `level` up. Only reads the stack (safe in the allocator
/// when names == false).
std::string traceback(lua_State* L, int level, bool names);
/// 10000000 -> "10,000,000".
std::string with_commas(std::uint64_t n);
/// 67108864 -> "64 MB", 1500 -> "1500 bytes".
std::string byte_text(std::size_t n);

/// The original C function a wrapper replaced, kept as the wrapper's first upvalue.
inline lua_CFunction original(lua_State* L) {
  return lua_tocfunction(L, lua_upvalueindex(1));
}
/// Replaces table[name] (table at `table`) by `wrapper` holding the old function as
/// upvalue 1.
void wrap_function(lua_State* L, int table, const char* name, lua_CFunction wrapper);

/// Gives the table at `table` a locked metatable whose __index is `missing` (consulted only
/// for absent keys: it names the rule when a forbidden name is asked for). Locked means
/// getmetatable returns "sandbox" and setmetatable on the table fails.
void lock_with_index(lua_State* L, int table, lua_CFunction missing);

void install_base(lua_State* L);
void install_random(lua_State* L);
void install_require(lua_State* L);
void install_string(lua_State* L);
void install_table(lua_State* L);
void install_pairs(lua_State* L);

}  // namespace pourlab::script
