# Tests of engine/geometry: closed forms, properties over random orientations, the hard
# cases, meshes (data/) and tables.
file(GLOB geometry_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(geometry_tests ${geometry_test_sources})
target_link_libraries(geometry_tests PRIVATE pourlab_geometry GTest::gtest_main)
target_compile_definitions(geometry_tests PRIVATE
  POURLAB_GEOMETRY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  POURLAB_MESHES="${CMAKE_CURRENT_SOURCE_DIR}/../../assets/meshes")
gtest_discover_tests(geometry_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS geometry)
