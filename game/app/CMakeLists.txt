# The pourlab command. One cmd_NAME.cpp per subcommand (see commands.hpp).
add_executable(pourlab
  main.cpp
)
target_link_libraries(pourlab PRIVATE pourlab_common pourlab_geometry CLI11::CLI11 nlohmann_json::nlohmann_json)
