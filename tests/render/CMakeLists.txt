# Rendering tests: offscreen frames against committed PNGs (golden/) with a tolerance,
# pixel probes, the view (scene building, options, the Display), and the window path under
# Xvfb. render_demo draws the catch scene to a PNG for a look (and for new goldens).
add_executable(render_demo render_demo_main.cpp)
target_link_libraries(render_demo PRIVATE pourlab_render)

add_executable(render_test render_probe_test.cpp render_golden_test.cpp render_set_test.cpp render_context_test.cpp
               frame_geometry_test.cpp render_kinds_test.cpp render_screens_test.cpp font_test.cpp
               render_stereo_test.cpp render_look_test.cpp)
target_link_libraries(render_test PRIVATE pourlab_render_internals GTest::gtest_main)
target_compile_definitions(render_test PRIVATE POURLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(render_test PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

add_executable(view_test view_test.cpp)
target_link_libraries(view_test PRIVATE pourlab_view_internals GTest::gtest_main)
gtest_discover_tests(view_test PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)

# The window path needs an X server: run the whole binary under a virtual one.
find_program(XVFB_RUN xvfb-run)
add_executable(render_window_test render_window_test.cpp)
target_link_libraries(render_window_test PRIVATE pourlab_view GTest::gtest_main)
pkg_check_modules(WINDOW_TEST_SDL2 REQUIRED IMPORTED_TARGET sdl2)
target_link_libraries(render_window_test PRIVATE PkgConfig::WINDOW_TEST_SDL2)
if(XVFB_RUN)
  add_test(NAME render_window_under_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:render_window_test>)
  # RUN_SERIAL like the other Xvfb tests: under ctest -j2 beside them it failed once (timing).
  set_tests_properties(render_window_under_xvfb PROPERTIES LABELS render TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# --video end to end (needs ffmpeg, which tools/packages.txt lists; skipped without it).
add_test(NAME render_video_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video_cli.sh $<TARGET_FILE:pourlab> ${CMAKE_SOURCE_DIR})
set_tests_properties(render_video_cli PROPERTIES LABELS render TIMEOUT 120 SKIP_RETURN_CODE 77)
