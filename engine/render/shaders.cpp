// GLSL sources (shaders.hpp). Lighting is one directional light plus ambient: enough for
// shape, and it keeps the software rasteriser fast.
#include "render/shaders.hpp"

#include <vector>

#include "render/render.hpp"

namespace pourlab::render {

namespace {
GLuint compile(const Gl& gl, const char* name, GLenum type, const char* src) {
  const GLuint s = gl.CreateShader(type);
  gl.ShaderSource(s, 1, &src, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::vector<char> log(4096, 0);
    gl.GetShaderInfoLog(s, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteShader(s);
    throw RenderError(std::string("shader ") + name + ": " + log.data());
  }
  return s;
}
}  // namespace

GLuint build_program(const Gl& gl, const char* name, const char* vertex, const char* fragment,
                     std::initializer_list<const char*> attributes) {
  const GLuint vs = compile(gl, name, GL_VERTEX_SHADER, vertex);
  const GLuint fs = compile(gl, name, GL_FRAGMENT_SHADER, fragment);
  const GLuint p = gl.CreateProgram();
  gl.AttachShader(p, vs);
  gl.AttachShader(p, fs);
  GLuint loc = 0;
  for (const char* a : attributes) gl.BindAttribLocation(p, loc++, a);
  gl.LinkProgram(p);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::vector<char> log(4096, 0);
    gl.GetProgramInfoLog(p, static_cast<GLsizei>(log.size()), nullptr, log.data());
    gl.DeleteProgram(p);
    throw RenderError(std::string("program ") + name + ": " + log.data());
  }
  return p;
}

const char* const kLitVertex = R"(#version 330 core
in vec3 a_pos;
in vec3 a_normal;
uniform mat4 u_viewproj;
out vec3 v_pos;
out vec3 v_normal;
void main() {
  v_pos = a_pos;
  v_normal = a_normal;
  gl_Position = u_viewproj * vec4(a_pos, 1.0);
}
)";

// u_glass = 1: a thin glass wall -- transparent face-on, more opaque at grazing angles
// (Fresnel-like), which is what makes a glass's outline readable.
const char* const kLitFragment = R"(#version 330 core
in vec3 v_pos;
in vec3 v_normal;
uniform vec4 u_color;
uniform vec3 u_to_light;
uniform vec3 u_eye;
uniform float u_glass;
uniform float u_specular;
uniform float u_ambient;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 to_eye = normalize(u_eye - v_pos);
  float diffuse = max(dot(n, u_to_light), 0.0);
  vec3 h = normalize(u_to_light + to_eye);
  float spec = u_specular * pow(max(dot(n, h), 0.0), 40.0);
  vec3 rgb = u_color.rgb * (u_ambient + (1.0 - u_ambient) * diffuse) + vec3(spec);
  float alpha = u_color.a;
  if (u_glass > 0.5) {
    float edge = 1.0 - abs(dot(n, to_eye));
    alpha = clamp(u_color.a + 0.55 * edge * edge, 0.0, 0.9);
  }
  o_color = vec4(rgb, alpha);
}
)";

const char* const kFloorVertex = R"(#version 330 core
in vec3 a_pos;
uniform mat4 u_viewproj;
out vec3 v_pos;
void main() {
  v_pos = a_pos;
  gl_Position = u_viewproj * vec4(a_pos, 1.0);
}
)";

// A 5 cm grid on the floor (a depth cue of its own), faded towards the edge, times the
// blurred shadow mask.
const char* const kFloorFragment = R"(#version 330 core
in vec3 v_pos;
uniform sampler2D u_mask;
uniform vec2 u_centre;
uniform float u_half;
uniform float u_strength;
out vec4 o_color;
void main() {
  vec2 uv = (v_pos.xz - u_centre) / u_half * 0.5 + 0.5;
  float shadow = texture(u_mask, uv).r;
  vec2 cell = abs(fract(v_pos.xz / 5.0 + 0.5) - 0.5) * 5.0;
  float line = 1.0 - smoothstep(0.04, 0.1, min(cell.x, cell.y));
  float fade = 1.0 - smoothstep(0.6, 1.0, length(uv * 2.0 - 1.0));
  vec3 base = mix(vec3(0.34, 0.35, 0.37), vec3(0.78, 0.76, 0.72) - 0.08 * line, fade);
  o_color = vec4(base * (1.0 - u_strength * shadow), 1.0);
}
)";

// p is moved along the light direction L to the floor: q = p - L (p.y - floor) / L.y;
// the mask covers the floor square [centre - half, centre + half]^2.
const char* const kShadowVertex = R"(#version 330 core
in vec3 a_pos;
uniform vec3 u_light;
uniform float u_floor_y;
uniform vec2 u_centre;
uniform float u_half;
uniform float u_point_size;
void main() {
  float above = a_pos.y - u_floor_y;
  vec3 q = a_pos - u_light * (above / u_light.y);
  vec2 uv = (q.xz - u_centre) / u_half;
  gl_Position = above < 0.0 ? vec4(2.0, 2.0, 2.0, 1.0) : vec4(uv, 0.0, 1.0);
  gl_PointSize = u_point_size;
}
)";

const char* const kShadowFragment = R"(#version 330 core
uniform float u_opacity;
out vec4 o_color;
void main() { o_color = vec4(u_opacity); }
)";

const char* const kBlurVertex = R"(#version 330 core
out vec2 v_uv;
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  v_uv = p * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

// 9 taps of a Gaussian with sigma = 2 texels along u_step.
const char* const kBlurFragment = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D u_src;
uniform vec2 u_step;
out vec4 o_color;
void main() {
  const float w[5] = float[5](0.2042, 0.1802, 0.1238, 0.0663, 0.0276);
  float s = texture(u_src, v_uv).r * w[0];
  for (int i = 1; i < 5; ++i) {
    s += texture(u_src, v_uv + u_step * float(i)).r * w[i];
    s += texture(u_src, v_uv - u_step * float(i)).r * w[i];
  }
  o_color = vec4(min(s, 1.0));
}
)";

// Sprite size: a sphere of radius r at clip depth w covers r * P11 * (height / 2) / w pixels
// of radius, P11 = 1 / tan(fov / 2).
const char* const kParticleVertex = R"(#version 330 core
in vec3 a_pos;
in float a_kind;
uniform mat4 u_viewproj;
uniform float u_radius_px;
uniform vec3 u_kinds[16];
out vec3 v_color;
void main() {
  gl_Position = u_viewproj * vec4(a_pos, 1.0);
  gl_PointSize = clamp(2.0 * u_radius_px / gl_Position.w, 2.0, 64.0);
  v_color = u_kinds[int(clamp(a_kind, 0.0, 15.0))];
}
)";

const char* const kParticleFragment = R"(#version 330 core
in vec3 v_color;
out vec4 o_color;
void main() {
  vec2 d = gl_PointCoord * 2.0 - 1.0;
  float rr = dot(d, d);
  if (rr > 1.0) discard;
  vec3 n = vec3(d.x, -d.y, sqrt(1.0 - rr));
  float diffuse = max(dot(n, normalize(vec3(0.3, 0.7, 0.6))), 0.0);
  o_color = vec4(v_color * (0.45 + 0.55 * diffuse) + 0.25 * pow(diffuse, 24.0), 1.0);
}
)";

const char* const kHudVertex = R"(#version 330 core
in vec2 a_pos;
in vec2 a_uv;
in vec4 a_color;
uniform vec2 u_size;
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = vec4(a_pos.x / u_size.x * 2.0 - 1.0, 1.0 - a_pos.y / u_size.y * 2.0, 0.0, 1.0);
}
)";

const char* const kHudFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 o_color;
void main() { o_color = vec4(v_color.rgb, v_color.a * texture(u_atlas, v_uv).r); }
)";

}  // namespace pourlab::render
