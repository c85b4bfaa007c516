# Google Benchmark suites: one executable per NAME_bench.cpp, built, and smoke-run by ctest (below).
# Run them with tools/bench; each docs/ report names the exact command behind its numbers.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE pourlab_common benchmark::benchmark)
  foreach(part pourlab_geometry pourlab_liquid pourlab_tracker pourlab_render pourlab_script pourlab_task pourlab_scenes pourlab_view)
    if(TARGET ${part})
      target_link_libraries(${name} PRIVATE ${part})
    endif()
  endforeach()
endforeach()

# A smoke run of every suite under ctest (label bench): each benchmark a moment (a tiny
# min_time), so a suite that crashes, throws or fails its own checks (SkipWithError) fails
# the tests. The numbers are not looked at: speed targets are read from tools/bench runs,
# never from tests. geometry's table builds (minutes) and replay's longer sessions are left
# to tools/bench.
set(bench_smoke_filter_geometry_bench "^exact_")
set(bench_smoke_filter_replay_bench "/0/")
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  set(filter ".")
  if(DEFINED bench_smoke_filter_${name})
    set(filter "${bench_smoke_filter_${name}}")
  endif()
  add_test(NAME bench.${name} COMMAND ${name} --benchmark_min_time=0.001 "--benchmark_filter=${filter}")
  set_tests_properties(bench.${name} PROPERTIES LABELS bench TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
endforeach()
