// The programs and their cached uniform locations (gpu_programs.hpp).
#include "render/gpu_programs.hpp"

#include <string>

#include "render/render.hpp"
#include "render/shaders.hpp"

namespace pourlab::render {

namespace {

// A full shadow darkens the floor by this fraction.
constexpr float kShadowStrength = 0.6f;
// The droplets' occlusion is scaled up by this before it darkens the floor: a stream 2-3
// mask texels wide keeps only about half its peak after the blur (sigma 2 texels), and the
// trainees need to see where it will land.
constexpr float kStreamShadowGain = 2.0f;

GLint uniform(const Gl& gl, GLuint program, const char* program_name, const char* name) {
  return uniform_location(gl, program, program_name, name);
}

// `with_colour`: the set's program takes its colours from its materials, not u_color.
LitProgram lit_program(const Gl& gl, const char* name, const std::string& fragment, bool with_colour = true,
                       const char* vertex = kLitVertex) {
  LitProgram p;
  p.id = build_program(gl, name, vertex, fragment.c_str(), {"a_pos", "a_normal"});
  p.viewproj = uniform(gl, p.id, name, "u_viewproj");
  p.to_light = uniform(gl, p.id, name, "u_to_light");
  p.eye = uniform(gl, p.id, name, "u_eye");
  if (with_colour) p.color = uniform(gl, p.id, name, "u_color");
  p.specular = uniform(gl, p.id, name, "u_specular");
  p.ambient = uniform(gl, p.id, name, "u_ambient");
  return p;
}

FloorProgram floor_program(const Gl& gl, bool shadowed) {
  const char* name = shadowed ? "floor" : "floor_plain";
  FloorProgram p;
  p.id = build_program(gl, name, kFloorVertex, floor_fragment(shadowed).c_str(), {"a_pos"});
  p.viewproj = uniform(gl, p.id, name, "u_viewproj");
  p.centre = uniform(gl, p.id, name, "u_centre");
  p.half = uniform(gl, p.id, name, "u_half");
  p.set = uniform(gl, p.id, name, "u_set");
  p.sink = uniform(gl, p.id, name, "u_sink");
  p.top_light = uniform(gl, p.id, name, "u_top_light");
  if (shadowed) {
    gl.UseProgram(p.id);
    gl.Uniform1i(uniform(gl, p.id, name, "u_mask"), 0);
    gl.Uniform1f(uniform(gl, p.id, name, "u_strength"), kShadowStrength);
    gl.Uniform1f(uniform(gl, p.id, name, "u_stream_gain"), kStreamShadowGain);
  }
  return p;
}

}  // namespace

GLint uniform_location(const Gl& gl, GLuint program, const char* program_name, const char* name) {
  const GLint at = gl.GetUniformLocation(program, name);
  if (at < 0) throw RenderError(std::string("program ") + program_name + " has no uniform " + name);
  return at;
}

Programs build_programs(const Gl& gl) {
  Programs ps;
  ps.lit = lit_program(gl, "lit", lit_fragment());
  ps.line = lit_program(gl, "line", line_fragment());
  ps.set.lit = lit_program(gl, "set", set_fragment(), false, kSetVertex);
  ps.set.part = uniform(gl, ps.set.lit.id, "set", "u_part");
  ps.set.set = uniform(gl, ps.set.lit.id, "set", "u_set");

  GlassProgram& g = ps.glass;
  g.id = build_program(gl, "glass", kGlassVertex, kGlassFragment, {"a_pos", "a_normal"});
  g.viewproj = uniform(gl, g.id, "glass", "u_viewproj");
  g.to_light = uniform(gl, g.id, "glass", "u_to_light");
  g.eye = uniform(gl, g.id, "glass", "u_eye");
  g.color = uniform(gl, g.id, "glass", "u_color");
  g.facing = uniform(gl, g.id, "glass", "u_facing");

  ps.floor_shadowed = floor_program(gl, true);
  ps.floor_plain = floor_program(gl, false);

  ShadowProgram& s = ps.shadow;
  s.id = build_program(gl, "shadow", kShadowVertex, kShadowFragment, {"a_pos"});
  s.light = uniform(gl, s.id, "shadow", "u_light");
  s.floor_y = uniform(gl, s.id, "shadow", "u_floor_y");
  s.centre = uniform(gl, s.id, "shadow", "u_centre");
  s.half = uniform(gl, s.id, "shadow", "u_half");
  s.occlusion = uniform(gl, s.id, "shadow", "u_occlusion");
  s.point_size = uniform(gl, s.id, "shadow", "u_point_size");

  BlurProgram& b = ps.blur;
  b.id = build_program(gl, "blur", kBlurVertex, kBlurFragment, {});
  b.step = uniform(gl, b.id, "blur", "u_step");
  gl.UseProgram(b.id);
  gl.Uniform1i(uniform(gl, b.id, "blur", "u_src"), 0);

  ParticleProgram& p = ps.particle;
  p.id = build_program(gl, "particle", kParticleVertex, kParticleFragment, {"a_pos", "a_kind"});
  p.viewproj = uniform(gl, p.id, "particle", "u_viewproj");
  p.radius_px = uniform(gl, p.id, "particle", "u_radius_px");
  gl.UseProgram(p.id);
  gl.Uniform1i(uniform(gl, p.id, "particle", "u_kinds"), 0);

  HudProgram& h = ps.hud;
  h.id = build_program(gl, "hud", kHudVertex, kHudFragment, {"a_pos", "a_uv", "a_color"});
  h.size = uniform(gl, h.id, "hud", "u_size");
  h.picture = uniform(gl, h.id, "hud", "u_picture");
  gl.UseProgram(h.id);
  gl.Uniform1i(uniform(gl, h.id, "hud", "u_atlas"), 0);
  gl.UseProgram(0);
  return ps;
}

void delete_programs(const Gl& gl, const Programs& ps) {
  for (GLuint id : {ps.lit.id, ps.line.id, ps.set.lit.id, ps.glass.id, ps.floor_shadowed.id, ps.floor_plain.id,
                    ps.shadow.id, ps.blur.id, ps.particle.id, ps.hud.id})
    gl.DeleteProgram(id);
}

}  // namespace pourlab::render
