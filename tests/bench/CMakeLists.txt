# Google Benchmark suites: one executable per NAME_bench.cpp (a name in bench_names and its
# libraries below), built, and smoke-run by ctest (below).
# Run them with tools/bench; each docs/ report names the exact command behind its numbers.
# White-box suites link a part's _internals (they time its stages on their own).
set(bench_libraries_audio_bench pourlab_audio)
set(bench_libraries_geometry_bench pourlab_geometry)
set(bench_libraries_liquid_bench pourlab_liquid_internals pourlab_scenes)
set(bench_libraries_render_bench pourlab_render)
set(bench_libraries_replay_bench pourlab_task pourlab_replay pourlab_view)
set(bench_libraries_tracker_bench pourlab_tracker_internals)
set(bench_names audio_bench geometry_bench liquid_bench render_bench replay_bench tracker_bench)
foreach(name IN LISTS bench_names)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${bench_libraries_${name}} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
endforeach()

# A smoke run of every suite under ctest (label bench): each benchmark a moment (a tiny
# min_time), so a suite that crashes, throws or fails its own checks (SkipWithError) fails
# the tests. The numbers are not looked at: speed targets are read from tools/bench runs,
# never from tests. geometry's table builds (minutes) and replay's longer sessions are left
# to tools/bench.
set(bench_smoke_filter_geometry_bench "^exact_")
set(bench_smoke_filter_replay_bench "/0/")
foreach(name IN LISTS bench_names)
  set(filter ".")
  if(DEFINED bench_smoke_filter_${name})
    set(filter "${bench_smoke_filter_${name}}")
  endif()
  add_test(NAME bench.${name} COMMAND ${name} --benchmark_min_time=0.001 "--benchmark_filter=${filter}")
  set_tests_properties(bench.${name} PROPERTIES LABELS bench TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
endforeach()
