# game/scenes: built-in scenes of `pourlab sim` (issue 3). One file per scene plus the
# registry; a new scene is its NAME_scene.cpp, one line below and one line in scene_list.inc.
add_library(pourlab_scenes STATIC
  bench_scene.cpp
  carry_scene.cpp
  channel_scene.cpp
  dam_scene.cpp
  paper_scene.cpp
  pour_scene.cpp
  rain_scene.cpp
  registry.cpp
)
pourlab_part_headers(pourlab_scenes PUBLIC scene.hpp PRIVATE basin_grid.hpp held_cup.hpp rim_pivot.hpp scene_list.inc)
target_link_libraries(pourlab_scenes PUBLIC pourlab_core pourlab_liquid pourlab_geometry)
