# tests/install: the installed tree works on its own (docs/install.md). Installs the built
# tree (no second build) into a scratch root, and packs and unpacks the .deb when cpack and
# dpkg-deb are there; plays, checks and replays from there with the source tree out of reach.
add_test(NAME install.scratch_root
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.scratch_root PROPERTIES LABELS install TIMEOUT 300)
