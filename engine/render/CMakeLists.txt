# engine/render: one OpenGL 3.3 core renderer over small context backends (render.hpp).
# GL itself is never linked: entry points come from the context (gl_api.hpp says why).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)   # headers only; dlopen'ed
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(EGL IMPORTED_TARGET egl)
find_path(STB_INCLUDE_DIR stb/stb_truetype.h REQUIRED)
find_path(GLCOREARB_INCLUDE_DIR GL/glcorearb.h REQUIRED)

add_library(pourlab_render STATIC
  body_mesh.cpp
  context_choice.cpp
  context_egl.cpp
  context_osmesa.cpp
  context_sdl.cpp
  fluid_pass.cpp
  fluid_shaders.cpp
  font.cpp
  frame_geometry.cpp
  gl_api.cpp
  gpu_passes.cpp
  gpu_programs.cpp
  gpu_resources.cpp
  hud_build.cpp
  image_io.cpp
  image_scale.cpp
  mesh_build.cpp
  painter.cpp
  renderer.cpp
  screen_build.cpp
  set_build.cpp
  set_shaders.cpp
  shaders.cpp
  stereo_compose.cpp
  stereo_view.cpp
)
pourlab_part_headers(pourlab_render
  PUBLIC
    render.hpp
  PRIVATE
    fluid_pass.hpp
    fluid_shaders.hpp
    font.hpp
    frame_geometry.hpp
    gl_api.hpp
    gpu_passes.hpp
    gpu_programs.hpp
    gpu_resources.hpp
    hud_build.hpp
    mesh_build.hpp
    painter.hpp
    screen_box.hpp
    screen_build.hpp
    set_build.hpp
    shaders.hpp
    stereo_compose.hpp
    stereo_view.hpp
)
target_link_libraries(pourlab_render PUBLIC pourlab_core pourlab_geometry
                      PRIVATE PkgConfig::SDL2 ${CMAKE_DL_LIBS})
target_include_directories(pourlab_render PRIVATE ${OSMESA_INCLUDE_DIRS} ${STB_INCLUDE_DIR}
                           ${GLCOREARB_INCLUDE_DIR})
find_path(EGLEXT_INCLUDE_DIR EGL/eglext.h HINTS ${EGL_INCLUDE_DIRS})
if(EGL_FOUND AND EGLEXT_INCLUDE_DIR)
  target_compile_definitions(pourlab_render PRIVATE POURLAB_HAVE_EGL)
  target_link_libraries(pourlab_render PRIVATE PkgConfig::EGL)
endif()
# renderer.cpp and hud_build.cpp still convert int to float implicitly in a dozen places;
# the renderer's split into passes (issue 21) rewrites those lines and then drops this.
target_compile_options(pourlab_render PRIVATE -Wno-conversion)
# stb headers trip -Wextra in their own code; they are not ours to fix.
set_source_files_properties(font.cpp image_io.cpp PROPERTIES COMPILE_OPTIONS "-Wno-missing-field-initializers;-Wno-unused-function;-Wno-sign-compare")
