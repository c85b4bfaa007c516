# game/script: the Lua embedding. Two libraries:
#   pourlab_script_sandbox  the sandbox (sandbox*.cpp, lua_*.cpp, script_error.cpp,
#                           pattern_cost.cpp): no engine types, tested on its own.
#   pourlab_script          the bindings of the engine (one wrap_TYPE.cpp per type: a new
#                           one is one more line in its list), on top of the sandbox.
#
# Which Lua: Debian ships liblua5.4 (compiled as C) and liblua5.4-c++ (the same sources
# compiled as C++, C linkage kept). We link lua5.4-c++ on purpose: there lua_error and every
# luaL_check* failure throw a C++ exception instead of longjmp-ing, so when a script passes a
# bad argument to a binding the binding's std::string/std::vector locals are destroyed
# properly. With the C build the longjmp would skip those destructors (leaks, and undefined
# behaviour for anything non-trivial), and every binding would have to be written without
# RAII. The cost: bindings must never `catch (...)` around Lua calls (it would swallow Lua's
# errors), which lua_checks.hpp's guarded() takes care of. Nothing else in the tree may link
# plain lua5.4 as well: one Lua per process.
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4-c++)

add_library(pourlab_script_sandbox STATIC
  did_you_mean.cpp
  language_text.cpp
  lua_checks.cpp
  lua_userdata.cpp
  pattern_cost.cpp
  sandbox.cpp
  sandbox_base.cpp
  sandbox_random.cpp
  sandbox_require.cpp
  sandbox_string.cpp
  sandbox_table.cpp
  sandbox_pairs.cpp
  sandbox_path.cpp
  script_console.cpp
  script_error.cpp
)
pourlab_part_headers(pourlab_script_sandbox
  PUBLIC
    did_you_mean.hpp
    language_text.hpp
    lua_checks.hpp
    lua_ref.hpp
    lua_userdata.hpp
    sandbox.hpp
    sandbox_path.hpp
    script_console.hpp
    script_error.hpp
  PRIVATE
    pattern_cost.hpp
    sandbox_internal.hpp
)
target_link_libraries(pourlab_script_sandbox PUBLIC pourlab_core PkgConfig::LUA)

add_library(pourlab_script STATIC
  wrap_body.cpp
  wrap_ledger.cpp
  wrap_scene.cpp
  wrap_tap.cpp
  wrap_vessel.cpp
)
pourlab_part_headers(pourlab_script PUBLIC wrap_scene.hpp)
target_link_libraries(pourlab_script PUBLIC pourlab_script_sandbox pourlab_liquid pourlab_geometry)
