add_executable(geometry_tests
  orientation_test.cpp
)
target_link_libraries(geometry_tests PRIVATE pourlab_geometry GTest::gtest_main)
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS geometry)
