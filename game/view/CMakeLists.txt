# game/view: from the liquid world and the task's HUD to render::Scene; display options; the
# Display the task runtime calls once per frame; the mouse and gamepad inputs (issue 5).
# The Display needs the liquid world; until that part is built, only the options exist.
pkg_check_modules(VIEW_SDL2 REQUIRED IMPORTED_TARGET sdl2)
if(TARGET pourlab_liquid)
  add_library(pourlab_view STATIC
    display.cpp
    display_options.cpp
    scene_builder.cpp
    video_writer.cpp
    window_input.cpp
    wrap_text.cpp
  )
  target_link_libraries(pourlab_view PUBLIC pourlab_common CLI11::CLI11 pourlab_render
                        pourlab_liquid PRIVATE PkgConfig::VIEW_SDL2)
else()
  add_library(pourlab_view STATIC display_options.cpp)
  target_link_libraries(pourlab_view PUBLIC pourlab_common CLI11::CLI11)
endif()
