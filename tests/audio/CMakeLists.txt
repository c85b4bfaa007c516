# engine/audio (issue 18): the synthesiser's pitch against the formula, loudness, determinism,
# WAV, the ring; the cues read from a world. The command end to end: audio_cli_test.cpp.
add_executable(audio_tests synth_test.cpp cues_test.cpp)
target_link_libraries(audio_tests PRIVATE pourlab_audio GTest::gtest_main Threads::Threads)
gtest_discover_tests(audio_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS audio)
