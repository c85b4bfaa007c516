# The pourlab command. Each subcommand is one file cmd_NAME.cpp defining
#   void pourlab::app::register_NAME(CLI::App& app, Selected& selected);
# The list of subcommands is generated from those files, so adding a command is adding a
# file: nothing else to edit (commands.hpp explains the contract).
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
list(SORT command_sources)
set(command_list "")
foreach(src IN LISTS command_sources)
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "^cmd_" "" name ${stem})
  string(APPEND command_list "POURLAB_COMMAND(${name})\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/pourlab/command_list.inc CONTENT "${command_list}")

# What the commands share (the play loop, the game's screens): a library of its own, so the
# tests can drive it with a scripted display.
file(GLOB app_support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support_*.cpp)
add_library(pourlab_app_support STATIC ${app_support_sources})
target_include_directories(pourlab_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pourlab_app_support PUBLIC pourlab_common CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
add_executable(pourlab main.cpp ${command_sources})
target_link_libraries(pourlab PRIVATE pourlab_app_support)
# Every part's library the command may use, as the parts appear.
foreach(part pourlab_geometry pourlab_liquid pourlab_tracker pourlab_render pourlab_script pourlab_task pourlab_scenes pourlab_view)
  if(TARGET ${part})
    target_link_libraries(pourlab_app_support PUBLIC ${part})
  endif()
endforeach()
