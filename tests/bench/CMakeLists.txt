# Google Benchmark suites: one executable per NAME_bench.cpp, built (not run by ctest).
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
