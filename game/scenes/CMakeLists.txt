# game/scenes: built-in scenes of `pourlab sim` (issue 3). One file per scene plus the
# registry; a new scene is its NAME_scene.cpp and one line in scene_list.inc.
file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pourlab_scenes STATIC ${scene_sources})
target_link_libraries(pourlab_scenes PUBLIC pourlab_common pourlab_liquid pourlab_geometry)
