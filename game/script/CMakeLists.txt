# game/script: the Lua embedding. Two libraries:
#   pourlab_script_sandbox  the sandbox (sandbox*.cpp, lua_*.cpp, script_error.cpp,
#                           pattern_cost.cpp): no engine types, tested on its own.
#   pourlab_script          everything else in this folder (the wrap_*.cpp bindings, added by
#                           the task runtime's author without editing this file: the glob
#                           below picks them up), on top of the sandbox.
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

set(sandbox_sources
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
  script_error.cpp
)
list(TRANSFORM sandbox_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(pourlab_script_sandbox STATIC ${sandbox_sources})
target_link_libraries(pourlab_script_sandbox PUBLIC pourlab_common PkgConfig::LUA)

file(GLOB script_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM script_sources ${sandbox_sources})
if(script_sources)
  add_library(pourlab_script STATIC ${script_sources})
  set(script_scope PUBLIC)
else()
  add_library(pourlab_script INTERFACE)
  set(script_scope INTERFACE)
endif()
target_link_libraries(pourlab_script ${script_scope} pourlab_script_sandbox)
# The engine parts the bindings wrap, as they appear.
foreach(part pourlab_geometry pourlab_liquid)
  if(TARGET ${part})
    target_link_libraries(pourlab_script ${script_scope} ${part})
  endif()
endforeach()
