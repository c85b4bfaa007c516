#pragma once
// The renderer's GL programs (shaders.hpp has their sources), each with the locations of its
// uniforms looked up once when it is linked: a pass sets uniforms through these, never by
// name in a frame. Uniforms that never change (texture units, the shadow's strength) are set
// here once too. Private to engine/render.
#include "render/gl_api.hpp"

namespace pourlab::render {

/// Lit triangles (taps, liquid) and the rims' and marks' ribbons: one lighting (shaders.cpp).
struct LitProgram {
  GLuint id = 0;
  GLint viewproj = -1, to_light = -1, eye = -1, color = -1, specular = -1, ambient = -1;
};
/// Translucent vessel walls.
struct GlassProgram {
  GLuint id = 0;
  GLint viewproj = -1, to_light = -1, eye = -1, color = -1, facing = -1;
};
/// A scene set's boxes: the lit program's uniforms, the part (its material) and the set.
struct SetProgram {
  LitProgram lit;
  GLint part = -1, set = -1;
};
/// The floor (a set's counter top, with its sink), with or without the shadow mask.
struct FloorProgram {
  GLuint id = 0;
  GLint viewproj = -1, centre = -1, half = -1, set = -1, sink = -1, top_light = -1;
};
/// Shadow casters projected onto the floor square, into the mask.
struct ShadowProgram {
  GLuint id = 0;
  GLint light = -1, floor_y = -1, centre = -1, half = -1, occlusion = -1, point_size = -1;
};
/// One direction of the mask's separable blur.
struct BlurProgram {
  GLuint id = 0;
  GLint step = -1;
};
/// Particles as sphere sprites, coloured from the kinds' table (a texture on unit 0).
struct ParticleProgram {
  GLuint id = 0;
  GLint viewproj = -1, radius_px = -1;
};
/// The HUD in window pixels, textured from the font atlas (or from a picture's texture).
struct HudProgram {
  GLuint id = 0;
  GLint size = -1;
  GLint picture = -1;
};

struct Programs {
  LitProgram lit, line;
  SetProgram set;
  GlassProgram glass;
  FloorProgram floor_shadowed, floor_plain;
  ShadowProgram shadow;
  BlurProgram blur;
  ParticleProgram particle;
  HudProgram hud;
};

/// The location of a uniform `program` uses; throws RenderError naming the program and the
/// uniform when it has none (-1 would make every later set of it silently do nothing).
GLint uniform_location(const Gl& gl, GLuint program, const char* program_name, const char* name);

/// Builds and links every program and caches its uniforms' locations; throws RenderError
/// with the driver's log when one does not build, or naming a uniform a program lacks (a
/// shader and its cache out of step).
Programs build_programs(const Gl& gl);
void delete_programs(const Gl& gl, const Programs& programs);

}  // namespace pourlab::render
