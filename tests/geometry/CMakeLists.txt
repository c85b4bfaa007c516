# Tests of engine/geometry: closed forms, properties over random orientations, the hard
# cases, meshes (data/) and tables.
add_executable(geometry_tests
  closed_forms_test.cpp
  hard_cases_test.cpp
  obj_mesh_test.cpp
  obj_strict_test.cpp
  orientation_test.cpp
  properties_test.cpp
  shapes_test.cpp
  tabled_test.cpp
)
target_link_libraries(geometry_tests PRIVATE pourlab_geometry GTest::gtest_main)
target_compile_definitions(geometry_tests PRIVATE
  POURLAB_GEOMETRY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  POURLAB_MESHES="${CMAKE_CURRENT_SOURCE_DIR}/../../assets/meshes")
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS geometry)

# `pourlab vessel` from outside: runs the built binary (tests/app's runner).
add_executable(vessel_command_tests vessel_command.cpp ../app/run_command.cpp)
target_link_libraries(vessel_command_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(vessel_command_tests PRIVATE POURLAB_BIN="$<TARGET_FILE:pourlab>"
  POURLAB_GEOMETRY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(vessel_command_tests pourlab)
gtest_discover_tests(vessel_command_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS geometry)
