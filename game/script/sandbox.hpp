#pragma once
// The Lua sandbox that task scripts run in (docs/sandbox.md has the rules and why).
//
// Task files are shared between schools and are code, so a script gets only base (without
// dofile, loadfile, or load of binary chunks), string (without dump), table, math and utf8;
// `require` of modules under scripts/lib/ only; math.random bound to the engine's seeded
// generator; a memory cap (counting allocator); an instruction budget per call into the
// script plus a wall-clock safety net; and guards on the library calls that run long inside
// C where no count hook fires (string.rep, the pattern functions, table.concat, ...).
// Breaking a rule is a ScriptError naming the file, the line and the rule; nothing a script
// does can crash the process, hang it, touch a file or run a program.
//
// Using it (the task runtime and the wrap_*.cpp bindings):
//
//   Sandbox box({.scripts_dir = "scripts"});
//   box.run_file("scripts/tasks/catch.lua", 1);          // leaves the task table on the stack
//   lua_State* L = box.state();
//   // ... check it is a table, keep it with LuaRef (lua_ref.hpp) ...
//   lua_pushliteral(L, "update"); lua_rawget(L, -2);     // raw: no metamethod runs here
//   push scene; lua_pushnumber(L, dt);
//   box.call(2, 0, "update()");                          // throws ScriptError
//
// Rules for C++ code that touches script values (why: an error outside a protected call
// would abort the process):
// * Anything that can run script code or raise -- lua_gettable/lua_getfield on a script's
//   table (metamethods), lua_call, luaL_check* -- happens inside call(), protect(), or a
//   binding called from the script. Plain pushes and lua_rawget on your own tables are safe
//   anywhere.
// * Bindings are C functions wrapped with guarded() (lua_checks.hpp) so that a C++
//   exception becomes a Lua error at the script's line instead of unwinding through Lua.
// * Never `catch (...)` around Lua API calls in a binding: Lua here is compiled as C++ and
//   its errors are C++ exceptions (that is why destructors in bindings run; see
//   game/script/CMakeLists.txt).
//
// Determinism: the budget is a count of VM instructions (plus deterministic charges for
// long library calls), so the same script and inputs stop at the same instruction on every
// run; the wall clock never changes a result, it only turns a runaway into an error.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include <string_view>

#include "core/random.hpp"
#include "script/script_error.hpp"

struct lua_State;

namespace pourlab::script {

struct Limits {
  /// Bytes the Lua state may hold (the counting allocator refuses more).
  std::size_t memory_bytes = 64u << 20;
  /// VM instructions per call into the script (call()/protect()); nested calls share it.
  std::uint64_t instructions = 10'000'000;
  /// Safety net only: a call still running after this much wall time is stopped. Far above
  /// what a full instruction budget takes (about 0.1 s of CPU), so that a loaded machine
  /// never turns a good script into an error; it exists for work the count cannot see.
  std::chrono::milliseconds wall_clock{5000};
  /// Largest string string.rep, table.concat and string.format may produce.
  std::size_t string_bytes = 16u << 20;
  /// Largest worst-case step count of one pattern call (find/match/gmatch/gsub), estimated
  /// before the call from the pattern and the subject length (docs/sandbox.md derives it).
  double pattern_steps = 1e7;
};

struct SandboxOptions {
  /// The folder holding tasks/ and lib/; require("util") loads scripts_dir/lib/util.lua.
  std::filesystem::path scripts_dir = "scripts";
  /// The folder of the task file, where it may name files beside assets/ (sandbox_path.hpp);
  /// empty: none.
  std::filesystem::path task_dir{};
  Limits limits{};
  /// 64 uniformly distributed bits from the engine's seeded generator; math.random draws
  /// from it. Empty: a private generator seeded with `seed` (tests, `pourlab check`).
  std::function<std::uint64_t()> random_bits{};
  /// math.randomseed(n) calls this (the engine re-seeds its generator). Empty:
  /// math.randomseed is a sandbox error, because the engine owns the seed.
  std::function<void(std::uint64_t)> random_seed{};
  std::uint64_t seed = 0;
  /// Where print() and warn() go, one line per call (no trailing newline), prefixed with
  /// where the script called it ("scripts/tasks/x.lua:12: "). Empty: dropped.
  std::function<void(std::string_view)> print{};
};

class Sandbox {
 public:
  explicit Sandbox(SandboxOptions options = {});
  ~Sandbox();
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  /// The state, for pushing values and registering bindings. Owned by the sandbox.
  lua_State* state() const { return L_; }
  /// The sandbox that owns L (bindings use it; no globals: it is the allocator's userdata).
  static Sandbox& from(lua_State* L);

  /// Reads, compiles (text only) and runs the file under a fresh budget; leaves nresults
  /// values on the stack (LUA_MULTRET = -1 for all) and returns how many. The chunk name
  /// is chunk_name, or else the path relative to the parent of scripts_dir when it lies
  /// inside it ("scripts/tasks/catch.lua"), or else the path as given.
  int run_file(const std::filesystem::path& path, int nresults = 1,
               std::string_view chunk_name = {});
  /// The same for source text in memory (tests, the command line); chunk_name is shown in
  /// messages as given.
  int run_string(std::string_view source, std::string_view chunk_name, int nresults = 1);

  /// Calls the function below the nargs arguments on top of the stack, like lua_pcall, under
  /// a fresh instruction budget (or `instructions` when given) unless already inside a call.
  /// Leaves nresults results and returns how many. On any error the function and arguments
  /// are popped and a ScriptError is thrown; `context` ("update()") ends its message.
  int call(int nargs, int nresults, std::string_view context,
           std::optional<std::uint64_t> instructions = std::nullopt);

  /// Runs C++ code that touches script values (reads fields of a script's table, calls its
  /// functions with lua_call, uses luaL_check*) in a protected call under the budget; a Lua
  /// error becomes a ScriptError, a C++ exception thrown by fn is rethrown unchanged.
  /// fn runs in a C function's own frame: the top `nargs` values of the stack are moved
  /// there and are fn's indices 1..nargs (reach anything else through a LuaRef); whatever
  /// fn leaves on its stack is dropped, so copy results into C++ variables.
  void protect(const std::function<void(lua_State*)>& fn, std::string_view context,
               int nargs = 0);

  /// Pops the top value into the global `name` (raw set: bindings and the task API).
  void set_global(const char* name);

  /// Replaces the engine generator hooks (the world may be made after the sandbox).
  void set_random(std::function<std::uint64_t()> bits,
                  std::function<void(std::uint64_t)> seed = {});

  /// Charges `cost` instructions to the running call's budget; a binding doing work
  /// proportional to its input calls it so that the budget covers the work. Raises the
  /// time-budget error when the budget runs out. Only from inside a call into the script.
  void charge(std::uint64_t cost);

  /// Records a broken sandbox rule and raises it as a Lua error at the script's current
  /// line. Such an error cannot be caught by pcall in the script: it ends the whole call.
  [[noreturn]] void violation(Rule rule, const std::string& message);

  const Limits& limits() const { return options_.limits; }
  const std::filesystem::path& scripts_dir() const { return options_.scripts_dir; }
  const std::filesystem::path& task_dir() const { return options_.task_dir; }
  /// Bytes the state holds now, and the most it held.
  std::size_t memory_in_use() const { return memory_in_use_; }
  std::size_t memory_peak() const { return memory_peak_; }
  /// Instructions (and charges) used by the last or current outermost call.
  std::uint64_t instructions_used() const { return used_; }

  // Internals shared with the sandbox's own C functions (sandbox_*.cpp). Not for bindings.
  struct Hooks;

 private:
  friend struct Hooks;
  struct Violation {
    Rule rule;
    std::string file;
    int line;
    std::string message;
    std::string traceback;
  };

  void open_libraries();
  int run_chunk(std::string_view source, const std::string& chunk_name, int nresults);
  void begin_call(std::optional<std::uint64_t> instructions);
  void end_call();
  [[noreturn]] void throw_error(int status, std::string_view context,
                                std::string_view fallback_file);
  std::string chunk_name_for(const std::filesystem::path& path) const;
  /// Lua cuts a chunk's name in messages to LUA_IDSIZE - 1 (59) characters: the end of a
  /// '='-name, the start of an '@'-name ("..." and the rest). A task under a long folder
  /// would lose its file name. This gives back the whole name of a chunk loaded here
  /// whose cut form `shown` is, or `shown` itself.
  std::string full_chunk_name(const std::string& shown) const;

  SandboxOptions options_;
  lua_State* L_ = nullptr;
  // Counting allocator state: bytes held (sum of nsize - (ptr ? osize : 0)), peak, and
  // whether the cap is enforced (only inside a protected call: outside one a refused
  // allocation would abort the process).
  std::size_t memory_in_use_ = 0;
  std::size_t memory_peak_ = 0;
  // Budget of the current outermost call. depth_ > 0 while inside call()/protect()/run_*.
  int depth_ = 0;
  std::uint64_t used_ = 0;
  std::uint64_t budget_ = 0;
  std::chrono::steady_clock::time_point deadline_{};
  int hook_every_ = 0;  // the count hook's current interval (1 once the call must stop)
  // The first broken rule of this call; set, it makes the hook and pcall re-raise.
  std::optional<Violation> violation_;
  // Where the last error was raised and the stack then (the message handler fills them).
  std::string last_traceback_;
  std::string last_file_;
  int last_line_ = 0;
  Rng private_rng_{0};
  std::vector<std::string> chunk_names_;  // every chunk loaded, as errors should name it
};

}  // namespace pourlab::script
