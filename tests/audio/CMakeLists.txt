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
