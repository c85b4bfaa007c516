# game/view: from the liquid world and the task's HUD to render::Scene; display options; the
# Display the task runtime calls once per frame; the mouse and gamepad inputs (issue 5).
add_library(pourlab_view STATIC
  display_options.cpp
)
target_link_libraries(pourlab_view PUBLIC pourlab_common CLI11::CLI11)
