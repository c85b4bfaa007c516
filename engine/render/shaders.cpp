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

// The lighting both lit programs share: diffuse from one directional light over an ambient
// floor, plus Blinn-Phong with exponent 40: x^40 = x^32 x^8 by squaring, which llvmpipe runs
// much faster than pow (an exp2/log2 pair per pixel). One copy, so lit triangles and
// tubes stay lit alike.
const char* const kLighting = R"(#version 330 core
in vec3 v_pos;
in vec3 v_normal;
uniform vec4 u_color;
uniform vec3 u_to_light;
uniform vec3 u_eye;
uniform float u_specular;
uniform float u_ambient;
out vec4 o_color;
vec3 lit(vec3 n, vec3 to_eye) {
  float diffuse = max(dot(n, u_to_light), 0.0);
  float x = max(dot(n, normalize(u_to_light + to_eye)), 0.0);
  float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
  float spec = u_specular * x16 * x16 * x8;
  return u_color.rgb * (u_ambient + (1.0 - u_ambient) * diffuse) + vec3(spec);
}
)";

std::string lit_fragment() {
  return std::string(kLighting) + R"(
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  o_color = vec4(lit(n, normalize(u_eye - v_pos)), u_color.a);
}
)";
}

// Rims and marks: ribbons facing the eye (mesh_build.hpp, add_ribbon) shaded as round
// tubes. v_normal = s * side with |s| the distance from the axis in radii (the ribbon
// reaches a pixel beyond |s| = 1): the tube's normal is s * side + sqrt(1 - s^2) towards
// the eye. Antialiasing is analytic: fwidth(|s|) is how much |s| changes over one pixel,
// so (1 - |s|) / fwidth(|s|) is the signed distance to the tube's edge in pixels, and a
// pixel centred there is covered by about that + 0.5 of it -- the alpha, clamped to 0..1.
// Blended over what is behind, the line is as smooth as multisampling would make it, for
// the price of its own few pixels.
std::string line_fragment() {
  return std::string(kLighting) + R"(
void main() {
  float d = length(v_normal), s = min(d, 1.0);
  vec3 to_eye = normalize(u_eye - v_pos);
  vec3 n = normalize(v_normal / max(d, 1.0) + to_eye * sqrt(1.0 - s * s));
  float coverage = clamp((1.0 - d) / max(fwidth(d), 1e-4) + 0.5, 0.0, 1.0);
  o_color = vec4(lit(n, to_eye), coverage);
}
)";
}

// Glass walls, lit per vertex: a thin glass wall is transparent face-on and more opaque at
// grazing angles (Fresnel-like), which is what makes a glass's outline readable. The walls
// are the largest translucent area of a frame and are drawn twice (back faces, then front
// faces), so their colour and opacity are computed at the vertices and interpolated: on
// meshes of 48+ segments the Fresnel term varies slowly enough for that, and the fragment
// shader is a plain copy. u_facing is +1 for the front-face pass, -1 for the back faces
// (whose normals point away from the eye).
const char* const kGlassVertex = R"(#version 330 core
in vec3 a_pos;
in vec3 a_normal;
uniform mat4 u_viewproj;
uniform vec4 u_color;
uniform vec3 u_to_light;
uniform vec3 u_eye;
uniform float u_facing;
out vec4 v_color;
void main() {
  vec3 n = normalize(a_normal) * u_facing;
  vec3 to_eye = normalize(u_eye - a_pos);
  float diffuse = max(dot(n, u_to_light), 0.0);
  float spec = 0.5 * pow(max(dot(n, normalize(u_to_light + to_eye)), 0.0), 24.0);
  float edge = 1.0 - abs(dot(n, to_eye));
  v_color = vec4(u_color.rgb * (0.38 + 0.62 * diffuse) + vec3(spec),
                 clamp(u_color.a + 0.55 * edge * edge, 0.0, 0.9));
  gl_Position = u_viewproj * vec4(a_pos, 1.0);
}
)";

const char* const kGlassFragment = R"(#version 330 core
in vec4 v_color;
out vec4 o_color;
void main() { o_color = v_color; }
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

// A 5 cm grid on the floor (a depth cue of its own), faded towards the edge, darkened by
// the blurred shadow mask where there are shadows (FLOOR_SHADOW): the mask's red channel is
// the solid casters' occlusion, its green the droplets', scaled by u_stream_gain (a thin
// stream's streak loses most of its peak to the blur) -- two blockers transmit
// (1 - a)(1 - b) of the light. Where the mask is known to be empty the program without
// FLOOR_SHADOW draws the floor without the texture read, llvmpipe's dearest operation here.
std::string floor_fragment(bool shadowed) {
  return std::string("#version 330 core\n") + (shadowed ? "#define FLOOR_SHADOW\n" : "") + kSetMaterials + R"(
in vec3 v_pos;
uniform sampler2D u_mask;
uniform vec2 u_centre;
uniform float u_half;
uniform float u_strength;
uniform float u_stream_gain;
uniform vec4 u_sink;
uniform float u_top_light;
out vec4 o_color;
void main() {
  vec2 uv = (v_pos.xz - u_centre) / u_half * 0.5 + 0.5;
  vec3 base;
  if (u_set != 0) {
    // A set's counter top (set_shaders.cpp) and its sink, lit as the set's boxes are from
    // above, a little darker far from the middle (a softer spotlight than the bare floor's).
    float inside;
    vec3 sink = set_sink(v_pos.xz, u_sink, inside);
    base = mix(set_top(v_pos.xz), sink, inside) * u_top_light;
    base *= 1.0 - 0.22 * smoothstep(0.5, 1.6, length(uv * 2.0 - 1.0));
  } else {
    vec2 cell = abs(fract(v_pos.xz / 5.0 + 0.5) - 0.5) * 5.0;
    float line = 1.0 - smoothstep(0.04, 0.1, min(cell.x, cell.y));
    float fade = 1.0 - smoothstep(0.6, 1.0, length(uv * 2.0 - 1.0));
    base = mix(vec3(0.34, 0.35, 0.37), vec3(0.78, 0.76, 0.72) - 0.08 * line, fade);
  }
#ifdef FLOOR_SHADOW
  vec2 m = texture(u_mask, uv).rg;
  float shadow = 1.0 - (1.0 - m.r) * (1.0 - min(1.0, u_stream_gain * m.g));
  base *= 1.0 - u_strength * shadow;
#endif
  o_color = vec4(base, 1.0);
}
)";
}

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

// Solid casters write (1, 0); droplets add (0, 1) each, so a dense stream is darker.
const char* const kShadowFragment = R"(#version 330 core
uniform vec2 u_occlusion;
out vec4 o_color;
void main() { o_color = vec4(u_occlusion, 0.0, 0.0); }
)";

const char* const kBlurVertex = R"(#version 330 core
out vec2 v_uv;
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  v_uv = p * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

// A Gaussian with sigma = 2 texels along u_step, 9 taps (weights w_0..w_4 at offsets 0..4)
// read as 5 bilinear samples: taps i and i+1 together weigh w_i + w_{i+1} and equal one
// linear-filtered sample at i + w_{i+1} / (w_i + w_{i+1}). Texture samples are what
// llvmpipe pays most for here, so this nearly halves the blur's cost for the same result.
const char* const kBlurFragment = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D u_src;
uniform vec2 u_step;
out vec4 o_color;
void main() {
  vec2 d1 = u_step * 1.4072, d2 = u_step * 3.2939;
  vec2 s = texture(u_src, v_uv).rg * 0.2042
         + (texture(u_src, v_uv + d1).rg + texture(u_src, v_uv - d1).rg) * 0.3040
         + (texture(u_src, v_uv + d2).rg + texture(u_src, v_uv - d2).rg) * 0.0939;
  o_color = vec4(min(s, vec2(1.0)), 0.0, 0.0);
}
)";

// Sprite size: a sphere of radius r at clip depth w covers r * P11 * (height / 2) / w pixels
// of radius, P11 = 1 / tan(fov / 2). The kind's colour is read from a 256 x 1 RGB32F table
// (frame_geometry.hpp, kind_table): one entry for every value of a kind, exact floats, and
// no limit of uniform space (GL 3.3 promises 1024 vertex uniform components, which 256
// colours would fill).
const char* const kParticleVertex = R"(#version 330 core
in vec3 a_pos;
in float a_kind;
uniform mat4 u_viewproj;
uniform float u_radius_px;
uniform sampler2D u_kinds;
out vec3 v_color;
void main() {
  gl_Position = u_viewproj * vec4(a_pos, 1.0);
  gl_PointSize = clamp(2.0 * u_radius_px / gl_Position.w, 2.0, 64.0);
  v_color = texelFetch(u_kinds, ivec2(int(clamp(a_kind, 0.0, 255.0)), 0), 0).rgb;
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
  // A sprite is lit in its own screen-aligned frame, not by the scene's light (render.hpp):
  // a fixed key light from the upper right front, (0.3, 0.7, 0.6) normalised, so every
  // droplet shows the same highlight wherever the scene's light points. The highlight
  // diffuse^24 = d^16 d^8 by squaring.
  float diffuse = max(dot(n, vec3(0.3094, 0.7220, 0.6189)), 0.0);
  float d2 = diffuse * diffuse, d4 = d2 * d2, d8 = d4 * d4;
  o_color = vec4(v_color * (0.45 + 0.55 * diffuse) + 0.25 * d8 * d8 * d8, 1.0);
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
uniform bool u_picture;  // the texture bound is a picture (RGB), not the font atlas (coverage)
out vec4 o_color;
void main() {
  o_color = u_picture ? vec4(texture(u_atlas, v_uv).rgb * v_color.rgb, v_color.a)
                      : vec4(v_color.rgb, v_color.a * texture(u_atlas, v_uv).r);
}
)";

}  // namespace pourlab::render
