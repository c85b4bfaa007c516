# engine/audio (issue 18): the synthesiser's pitch against the formula, loudness, determinism,
# WAV, the ring; the cues read from a world. The command end to end: audio_cli_test.cpp.
add_executable(audio_tests synth_test.cpp cues_test.cpp)
target_link_libraries(audio_tests PRIVATE pourlab_audio GTest::gtest_main Threads::Threads)
gtest_discover_tests(audio_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS audio)

# The command end to end: pourlab play --audio-out (runs the binary; the WAV analysed here).
add_executable(audio_cli_tests audio_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/app/run_command.cpp)
target_include_directories(audio_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
target_link_libraries(audio_cli_tests PRIVATE pourlab_audio nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(audio_cli_tests PRIVATE POURLAB_BIN="$<TARGET_FILE:pourlab>"
  POURLAB_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(audio_cli_tests pourlab)
gtest_discover_tests(audio_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "audio;app")

# The window's sound device (SDL2 audio) under a virtual X server: no sound system, one line
# and silence; SDL's dummy driver, the device opens.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME app.audio_window_under_xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" ${CMAKE_CURRENT_SOURCE_DIR}/window_audio_under_xvfb.sh
                   $<TARGET_FILE:pourlab> ${CMAKE_CURRENT_SOURCE_DIR}/fill_cylinder.lua)
  set_tests_properties(app.audio_window_under_xvfb PROPERTIES LABELS "app;audio" TIMEOUT 120 RUN_SERIAL TRUE)
endif()
