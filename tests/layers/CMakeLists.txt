# The build holds the layers: engine parts cannot include game/, no part includes a part
# above it or another part's private header (check_includes.py says how it probes).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers.includes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py
                 ${CMAKE_BINARY_DIR}/compile_commands.json ${CMAKE_SOURCE_DIR})
set_tests_properties(layers.includes PROPERTIES LABELS layers TIMEOUT 300)
