// The sandbox's core: the state, the counting allocator, the instruction budget, calls into
// the script and how their errors become ScriptError (sandbox.hpp, docs/sandbox.md).
#include "script/sandbox.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <system_error>

#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "script/sandbox_internal.hpp"

namespace pourlab::script {

namespace {

void* alloc_trampoline(void* ud, void* ptr, std::size_t osize, std::size_t nsize) {
  return Sandbox::Hooks::alloc(*static_cast<Sandbox*>(ud), ptr, osize, nsize);
}

// An error outside any protected call would make Lua abort the process. Lua is C++ here, so
// the panic function may throw instead (like the long jump the manual suggests); reaching it
// is a bug in C++ code that touched script values outside call()/protect().
int panic(lua_State* L) {
  const char* msg = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "?";
  throw ScriptError(Rule::internal, "", 0,
                    std::string("Lua error outside a protected call (a bug in the C++ side): ") +
                        msg);
}

// Splits "chunk:line: message" (how Lua prefixes positions). Finds the first ":<digits>:".
bool split_position(const std::string& text, std::string& file, int& line,
                    std::string& message) {
  for (std::size_t colon = text.find(':'); colon != std::string::npos;
       colon = text.find(':', colon + 1)) {
    std::size_t j = colon + 1;
    while (j < text.size() && text[j] >= '0' && text[j] <= '9') ++j;
    if (j == colon + 1 || j >= text.size() || text[j] != ':' || colon == 0) continue;
    if (j - colon > 9) continue;
    file = text.substr(0, colon);
    line = std::stoi(text.substr(colon + 1, j - colon - 1));
    std::size_t start = j + 1;
    if (start < text.size() && text[start] == ' ') ++start;
    message = text.substr(start);
    return true;
  }
  return false;
}

// A script file, through core/file_io.hpp's read_file: regular files only (a FIFO or a
// device is refused, never blocked on or read forever) under the task file cap.
std::string read_script_file(const std::filesystem::path& path, const std::string& name) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw ScriptError(Rule::file, name, 0, "cannot read the file: no such file");
  try {
    return pourlab::read_file(path, kMaxTaskFileBytes, "script file");
  } catch (const InputError& e) {
    throw ScriptError(Rule::file, name, 0, std::string("cannot read the file: ") + e.what());
  }
}

struct ProtectCall {
  const std::function<void(lua_State*)>* fn;
  Sandbox* box;
  std::exception_ptr* pending;
};

int protect_trampoline(lua_State* L) {
  auto* call = static_cast<ProtectCall*>(lua_touserdata(L, 1));
  lua_remove(L, 1);
  bool failed = false;
  try {
    (*call->fn)(L);
  } catch (const std::exception&) {  // Lua's own errors are not std::exception: they pass
    *call->pending = std::current_exception();
    failed = true;
  }
  if (failed) {
    lua_pushliteral(L, "C++ exception");
    lua_error(L);
  }
  return 0;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Helpers shared by the sandbox's files.

std::string with_commas(std::uint64_t n) {
  std::string digits = std::to_string(n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string byte_text(std::size_t n) {
  if (n >= (1u << 20) && n % (1u << 20) == 0) return std::to_string(n >> 20) + " MB";
  if (n >= (1u << 20)) return std::to_string((n + (1u << 19)) >> 20) + " MB";
  return std::to_string(n) + " bytes";
}

Location script_location(lua_State* L, int level) {
  lua_Debug ar;
  for (int lvl = level; lua_getstack(L, lvl, &ar) != 0; ++lvl) {
    lua_getinfo(L, "Sl", &ar);
    if (ar.currentline > 0) return {ar.short_src, ar.currentline};
  }
  return {};
}

std::string traceback(lua_State* L, int level, bool names) {
  std::string out = "stack traceback:";
  lua_Debug ar;
  int shown = 0;
  for (int lvl = level; lua_getstack(L, lvl, &ar) != 0; ++lvl) {
    if (++shown > 20) {
      out += "\n\t...";
      break;
    }
    lua_getinfo(L, names ? "Sln" : "Sl", &ar);
    out += "\n\t";
    out += ar.short_src;
    if (ar.currentline > 0) {
      out += ':';
      out += std::to_string(ar.currentline);
    }
    out += ": in ";
    if (names && ar.namewhat != nullptr && *ar.namewhat != '\0' && ar.name != nullptr)
      out += std::string(ar.namewhat) + " '" + ar.name + "'";
    else if (*ar.what == 'm')
      out += "main chunk";
    else if (*ar.what == 'C')
      out += "a C function";
    else
      out += "function <" + std::string(ar.short_src) + ":" + std::to_string(ar.linedefined) +
             ">";
  }
  return out;
}

void wrap_function(lua_State* L, int table, const char* name, lua_CFunction wrapper) {
  table = lua_absindex(L, table);
  lua_getfield(L, table, name);
  lua_pushcclosure(L, wrapper, 1);
  lua_setfield(L, table, name);
}

void lock_with_index(lua_State* L, int table, lua_CFunction missing) {
  table = lua_absindex(L, table);
  lua_createtable(L, 0, 2);
  lua_pushcfunction(L, missing);
  lua_setfield(L, -2, "__index");
  lua_pushliteral(L, "sandbox");
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, table);
}

// ---------------------------------------------------------------------------------------
// Hooks.

void* Sandbox::Hooks::alloc(Sandbox& box, void* ptr, std::size_t osize, std::size_t nsize) {
  // Lua passes osize = the block's size when ptr != NULL, and a type tag otherwise: so the
  // bytes held change by nsize - (ptr ? osize : 0).
  const std::size_t old = ptr != nullptr ? osize : 0;
  if (nsize == 0) {
    std::free(ptr);
    box.memory_in_use_ -= old;
    return nullptr;
  }
  if (nsize > old && box.depth_ > 0) {
    const std::size_t grow = nsize - old;
    const std::size_t cap = box.options_.limits.memory_bytes;
    const std::size_t allowed = box.violation_ ? cap + kMemoryHeadroom : cap;
    if (box.memory_in_use_ + grow > allowed) {
      if (!box.violation_ && box.L_ != nullptr) {
        // Only reads the stack: safe here, where Lua is in the middle of an operation.
        Location where = script_location(box.L_, 0);
        box.violation_ = Violation{Rule::memory_cap, where.file, where.line,
                                   "memory cap of " + byte_text(cap) + " exceeded",
                                   traceback(box.L_, 0, false)};
        // Stop at the next instruction even if the script catches the error (lua_sethook
        // is safe anywhere: lua.c calls it from a signal handler).
        box.hook_every_ = 1;
        lua_sethook(box.L_, &Hooks::count_hook, LUA_MASKCOUNT, 1);
      }
      return nullptr;  // Lua raises its memory error
    }
    // Work done while allocating costs budget too (kBytesPerInstruction).
    box.used_ += grow / kBytesPerInstruction;
    if (box.used_ > box.budget_ && box.hook_every_ != 1 && box.L_ != nullptr) {
      box.hook_every_ = 1;  // let the hook see it at the next instruction
      lua_sethook(box.L_, &Hooks::count_hook, LUA_MASKCOUNT, 1);
    }
  }
  void* p = std::realloc(ptr, nsize);
  if (p == nullptr) return nullptr;
  box.memory_in_use_ = box.memory_in_use_ - old + nsize;
  if (box.memory_in_use_ > box.memory_peak_) box.memory_peak_ = box.memory_in_use_;
  return p;
}

void Sandbox::Hooks::count_hook(lua_State* L, lua_Debug*) {
  Sandbox& box = Sandbox::from(L);
  box.used_ += static_cast<std::uint64_t>(box.hook_every_);
  if (box.depth_ == 0) return;  // no call to stop (C++ must not run script code here)
  if (box.violation_) raise_again(L);
  if (box.used_ > box.budget_)
    box.violation(Rule::time_budget,
                  "time budget exceeded (" + with_commas(box.budget_) + " instructions)");
  if (std::chrono::steady_clock::now() > box.deadline_)
    box.violation(Rule::wall_clock,
                  "wall-clock safety net of " +
                      std::to_string(box.options_.limits.wall_clock.count()) +
                      " ms exceeded before the instruction budget ran out");
}

void Sandbox::Hooks::raise_again(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  const Violation& v = *box.violation_;
  std::string text = format_script_error(v.file, v.line, v.message, "");
  lua_pushlstring(L, text.data(), text.size());
  lua_error(L);
  __builtin_unreachable();
}

int Sandbox::Hooks::message_handler(lua_State* L) {
  Sandbox& box = Sandbox::from(L);
  const int t = lua_type(L, 1);
  if (t != LUA_TSTRING && t != LUA_TNUMBER) {
    if (luaL_callmeta(L, 1, "__tostring") == 0 || lua_type(L, -1) != LUA_TSTRING) {
      lua_settop(L, 1);
      lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    }
  }
  // Level 0 is this handler; the error was raised at level 1 or above.
  Location where = script_location(L, 1);
  box.last_file_ = where.file;
  box.last_line_ = where.line;
  box.last_traceback_ = traceback(L, 1, true);
  return 1;
}

void Sandbox::Hooks::print(Sandbox& box, const Location& where, std::string_view line) {
  if (!box.options_.print) return;
  // "file:line: text", as errors read, so an editor jumps to the print that wrote it.
  if (where.file.empty()) return box.options_.print(line);
  std::string out = box.full_chunk_name(where.file) + ":" + std::to_string(where.line) + ": ";
  out += line;
  box.options_.print(out);
}

std::uint64_t Sandbox::Hooks::random_bits(Sandbox& box) {
  if (box.options_.random_bits) return box.options_.random_bits();
  // A private, seeded, platform-independent stream (core/random.hpp) for when the engine
  // gave none (tests, `pourlab check` before a world exists).
  return box.private_rng_.next();
}

bool Sandbox::Hooks::random_seed(Sandbox& box, std::uint64_t seed) {
  if (!box.options_.random_seed) return false;
  box.options_.random_seed(seed);
  return true;
}

// ---------------------------------------------------------------------------------------
// Sandbox.

Sandbox::Sandbox(SandboxOptions options) : options_(std::move(options)) {
  // "scripts/" and "scripts" are the same folder: chunk names and module names are made
  // from its last component and its parent.
  auto& dir = options_.scripts_dir;
  dir = dir.lexically_normal();
  if (!dir.has_filename() && dir.has_parent_path()) dir = dir.parent_path();
  private_rng_ = Rng(options_.seed);
  L_ = lua_newstate(&alloc_trampoline, this);
  if (L_ == nullptr) throw std::bad_alloc();
  lua_atpanic(L_, &panic);
  open_libraries();
  hook_every_ = kHookEvery;
  lua_sethook(L_, &Hooks::count_hook, LUA_MASKCOUNT, kHookEvery);
}

Sandbox::~Sandbox() {
  if (L_ != nullptr) lua_close(L_);
}

Sandbox& Sandbox::from(lua_State* L) {
  void* ud = nullptr;
  lua_getallocf(L, &ud);
  return *static_cast<Sandbox*>(ud);
}

void Sandbox::open_libraries() {
  // Only these five; io, os, package, debug and coroutine are never opened.
  static const luaL_Reg libs[] = {{LUA_GNAME, luaopen_base},       {LUA_STRLIBNAME, luaopen_string},
                                  {LUA_TABLIBNAME, luaopen_table}, {LUA_MATHLIBNAME, luaopen_math},
                                  {LUA_UTF8LIBNAME, luaopen_utf8}, {nullptr, nullptr}};
  for (const luaL_Reg* lib = libs; lib->func != nullptr; ++lib) {
    luaL_requiref(L_, lib->name, lib->func, 1);
    lua_pop(L_, 1);
  }
  install_base(L_);
  install_pairs(L_);
  install_random(L_);
  install_require(L_);
  install_string(L_);
  install_table(L_);
}

void Sandbox::begin_call(std::optional<std::uint64_t> instructions) {
  if (depth_ == 0) {
    used_ = 0;
    budget_ = instructions.value_or(options_.limits.instructions);
    deadline_ = std::chrono::steady_clock::now() + options_.limits.wall_clock;
    violation_.reset();
    last_traceback_.clear();
    last_file_.clear();
    last_line_ = 0;
    hook_every_ = kHookEvery;
    lua_sethook(L_, &Hooks::count_hook, LUA_MASKCOUNT, kHookEvery);  // restarts the count
  }
  ++depth_;
}

void Sandbox::end_call() {
  if (--depth_ == 0 && hook_every_ != kHookEvery) {  // back from "stop at once"
    hook_every_ = kHookEvery;
    lua_sethook(L_, &Hooks::count_hook, LUA_MASKCOUNT, kHookEvery);
  }
}

void Sandbox::charge(std::uint64_t cost) {
  used_ = cost > std::numeric_limits<std::uint64_t>::max() - used_
              ? std::numeric_limits<std::uint64_t>::max()
              : used_ + cost;
  if (depth_ == 0) return;
  if (violation_) Hooks::raise_again(L_);
  if (used_ > budget_)
    violation(Rule::time_budget, "time budget exceeded (" + with_commas(budget_) + " instructions)");
}

void Sandbox::violation(Rule rule, const std::string& message) {
  if (!violation_) {
    Location where = script_location(L_, 0);
    violation_ = Violation{rule, where.file, where.line, message, traceback(L_, 0, true)};
    hook_every_ = 1;  // from now on the hook re-raises at every instruction
    lua_sethook(L_, &Hooks::count_hook, LUA_MASKCOUNT, 1);
  }
  Hooks::raise_again(L_);
}

std::string Sandbox::chunk_name_for(const std::filesystem::path& path) const {
  // Relative to the folder that holds scripts/, so a task reads scripts/tasks/catch.lua
  // wherever the program runs from; anything else is shown as given.
  std::error_code ec;
  std::filesystem::path root = options_.scripts_dir.parent_path();
  if (root.empty()) root = ".";
  const auto canon_root = std::filesystem::weakly_canonical(root, ec);
  const auto canon = std::filesystem::weakly_canonical(path, ec);
  if (!ec) {
    const auto rel = canon.lexically_relative(canon_root);
    if (!rel.empty() && *rel.begin() != "..") return rel.generic_string();
  }
  return path.generic_string();
}

int Sandbox::run_file(const std::filesystem::path& path, int nresults,
                      std::string_view chunk_name) {
  const std::string name = chunk_name.empty() ? chunk_name_for(path) : std::string(chunk_name);
  const std::string source = read_script_file(path, name);
  return run_chunk(source, "@" + name, nresults);
}

int Sandbox::run_string(std::string_view source, std::string_view chunk_name, int nresults) {
  std::string name(1, '=');  // '=': shown as given, not as [string "..."]
  name += chunk_name;
  return run_chunk(source, name, nresults);
}

int Sandbox::run_chunk(std::string_view source, const std::string& chunk_name, int nresults) {
  const std::string shown = chunk_name.substr(1);
  if (!source.empty() && source[0] == LUA_SIGNATURE[0])
    throw ScriptError(Rule::sandbox, shown, 0,
                      "precompiled (binary) chunks are not allowed: task scripts are Lua "
                      "source (sandbox)");
  chunk_names_.push_back(shown);
  begin_call(std::nullopt);  // the cap holds while compiling, too
  const int status =
      luaL_loadbufferx(L_, source.data(), source.size(), chunk_name.c_str(), "t");
  end_call();
  if (status != LUA_OK) throw_error(status, "", shown);
  return call(0, nresults, "");
}

int Sandbox::call(int nargs, int nresults, std::string_view context,
                  std::optional<std::uint64_t> instructions) {
  const int base = lua_gettop(L_) - nargs;  // the function's index
  if (!lua_checkstack(L_, 2)) throw ScriptError(Rule::internal, "", 0, "Lua stack full");
  lua_pushcfunction(L_, &Hooks::message_handler);
  lua_insert(L_, base);
  begin_call(instructions);
  const int status = lua_pcall(L_, nargs, nresults, base);
  end_call();
  lua_remove(L_, base);
  if (status != LUA_OK) throw_error(status, context, "");
  return lua_gettop(L_) - (base - 1);
}

void Sandbox::protect(const std::function<void(lua_State*)>& fn, std::string_view context,
                      int nargs) {
  std::exception_ptr pending;
  ProtectCall pc{&fn, this, &pending};
  lua_pushcfunction(L_, &protect_trampoline);
  lua_pushlightuserdata(L_, &pc);
  lua_rotate(L_, -(nargs + 2), 2);  // [trampoline pc args...]
  try {
    call(nargs + 1, 0, context);
  } catch (const ScriptError&) {
    if (pending) std::rethrow_exception(pending);
    throw;
  }
}

void Sandbox::set_global(const char* name) {
  lua_rawgeti(L_, LUA_REGISTRYINDEX, LUA_RIDX_GLOBALS);  // [value _G]
  lua_insert(L_, -2);                                    // [_G value]
  lua_pushstring(L_, name);                              // [_G value name]
  lua_insert(L_, -2);                                    // [_G name value]
  lua_rawset(L_, -3);                                    // [_G]
  lua_pop(L_, 1);
}

void Sandbox::set_random(std::function<std::uint64_t()> bits,
                         std::function<void(std::uint64_t)> seed) {
  options_.random_bits = std::move(bits);
  options_.random_seed = std::move(seed);
}

std::string Sandbox::full_chunk_name(const std::string& shown) const {
  constexpr std::size_t kCut = LUA_IDSIZE - 1;  // what luaO_chunkid keeps
  for (const auto& name : chunk_names_) {
    if (name == shown) return name;
    if (name.size() <= kCut) continue;
    if (shown == name.substr(0, kCut)) return name;  // '=': the start kept
    if (shown.size() > 3 && shown.compare(0, 3, "...") == 0 && name.size() >= shown.size() - 3 &&
        name.compare(name.size() - (shown.size() - 3), std::string::npos, shown, 3) == 0)
      return name;  // '@': "..." and the end kept
  }
  return shown;
}

void Sandbox::throw_error(int status, std::string_view context, std::string_view fallback_file) {
  std::string text = lua_type(L_, -1) == LUA_TSTRING || lua_type(L_, -1) == LUA_TNUMBER
                         ? std::string(lua_tostring(L_, -1))
                         : std::string("(error object is not a string)");
  lua_pop(L_, 1);
  if (violation_) {
    Violation v = *violation_;
    v.file = v.file.empty() ? std::string(fallback_file) : full_chunk_name(v.file);
    throw ScriptError(v.rule, v.file, v.line, v.message, std::string(context), v.traceback);
  }
  Rule rule = Rule::runtime;
  if (status == LUA_ERRSYNTAX) rule = Rule::syntax;
  if (status == LUA_ERRMEM) rule = Rule::memory_cap;  // the real heap, not the cap
  if (status != LUA_ERRRUN && status != LUA_ERRSYNTAX && status != LUA_ERRMEM &&
      status != LUA_ERRERR) {
    rule = Rule::internal;
    text = "a C++ exception escaped a binding (wrap it in guarded())";
  }
  std::string file;
  std::string message;
  int line = 0;
  if (!split_position(text, file, line, message)) {
    file = last_file_.empty() ? std::string(fallback_file) : last_file_;
    line = last_line_;
    message = text;
  }
  file = full_chunk_name(file);
  throw ScriptError(rule, file, line, message, std::string(context), last_traceback_);
}

}  // namespace pourlab::script
