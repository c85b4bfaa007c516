# Tests of the liquid world (issue 3): the ledger, catching, dipping, pouring, the hard cases,
# and the built-in scenes of `pourlab sim`.
file(GLOB liquid_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(liquid_tests ${liquid_test_sources})
target_link_libraries(liquid_tests PRIVATE pourlab_liquid pourlab_scenes GTest::gtest_main)
gtest_discover_tests(liquid_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS liquid)
