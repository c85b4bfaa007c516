# One folder of tests per part; benchmarks in bench/ (built, not run by ctest).
# Tests that name files of the source tree (its tests/ data, tools/, scripts by path) get it
# as POURLAB_SOURCE_ROOT; the binary never does: it finds its data by itself (docs/install.md).
add_subdirectory(core)
add_subdirectory(layers)
add_subdirectory(geometry)
add_subdirectory(liquid)
add_subdirectory(tracker)
add_subdirectory(render)
add_subdirectory(audio)
add_subdirectory(script)
add_subdirectory(task)
add_subdirectory(replays)
add_subdirectory(app)
add_subdirectory(records)
add_subdirectory(install)
if(POURLAB_BENCHMARKS)
  add_subdirectory(bench)
endif()
