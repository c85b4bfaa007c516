# game/view: from the liquid world and the task's HUD to render::Scene; display options; the
# Display the task runtime calls once per frame; the mouse and gamepad inputs (issue 5),
# which implement game/task's PoseInput interface (pourlab_input, not the task runtime).
pkg_check_modules(VIEW_SDL2 REQUIRED IMPORTED_TARGET sdl2)
add_library(pourlab_view STATIC
  controls_help.cpp
  display.cpp
  display_options.cpp
  scene_builder.cpp
  ui_words.cpp
  video_writer.cpp
  window_input.cpp
  wrap_text.cpp
)
pourlab_part_headers(pourlab_view
  PUBLIC
    ui_words.hpp
    ui_words.inc
    view.hpp
  PRIVATE
    scene_builder.hpp
    video_writer.hpp
    window_input.hpp
)
target_link_libraries(pourlab_view PUBLIC pourlab_core pourlab_input pourlab_render pourlab_liquid
                      CLI11::CLI11 PRIVATE PkgConfig::VIEW_SDL2)
