# Tests of engine/geometry: closed forms, properties over random orientations, the hard
# cases, meshes (data/) and tables.
file(GLOB geometry_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(geometry_tests ${geometry_test_sources})
target_link_libraries(geometry_tests PRIVATE pourlab_geometry GTest::gtest_main)
target_compile_definitions(geometry_tests PRIVATE
  POURLAB_GEOMETRY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  POURLAB_MESHES="${CMAKE_CURRENT_SOURCE_DIR}/../../assets/meshes")
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS geometry)

# `pourlab vessel` from outside: runs the built binary (tests/app's runner).
if(TARGET pourlab)
  add_executable(vessel_command_tests vessel_command.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../app/run_command.cpp)
  target_link_libraries(vessel_command_tests PRIVATE pourlab_common nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(vessel_command_tests PRIVATE POURLAB_BIN="$<TARGET_FILE:pourlab>"
    POURLAB_GEOMETRY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(vessel_command_tests pourlab)
  gtest_discover_tests(vessel_command_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS geometry)
endif()
