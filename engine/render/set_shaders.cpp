// The scene sets' procedural materials (shaders.hpp): tiles, wood, brushed steel and paint,
// computed per pixel from the world position, so no image file is needed and the same
// position always gets the same colour. One copy of the material code serves the counter top
// (the floor program, which also lays the sink into it) and the set's boxes.
#include <string>

#include "render/shaders.hpp"

namespace pourlab::render {

// u_set: 1 = lab, 2 = kitchen (SetKind). Coordinates in cm along the surface.
// Detail finer than a pixel would shimmer (no mipmaps for a computed texture), so each
// pattern's fine detail fades out where fwidth says a cycle is under about two pixels.
const char* const kSetMaterials = R"(
uniform int u_set;
float set_hash(vec2 p) {
  p = fract(p * vec2(123.34, 456.21));
  p += dot(p, p + 45.32);
  return fract(p.x * p.y);
}
float set_noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(set_hash(i), set_hash(i + vec2(1.0, 0.0)), u.x),
             mix(set_hash(i + vec2(0.0, 1.0)), set_hash(i + vec2(1.0, 1.0)), u.x), u.y);
}
// 1 on the grout lines between tiles of `size` (every other row shifted by `shift` of a
// tile), 0 on the tiles; `id` is the tile's cell, for a slight shade per tile.
float set_grout(vec2 p, vec2 size, float shift, out vec2 id) {
  float row = floor(p.y / size.y);
  p.x += shift * size.x * mod(row, 2.0);
  id = floor(p / size);
  vec2 f = fract(p / size) * size;
  vec2 d = min(f, size - f);
  float w = max(0.1, 0.7 * max(fwidth(p.x), fwidth(p.y)));
  return 1.0 - smoothstep(0.12, 0.12 + w, min(d.x, d.y));
}
vec3 set_tiles(vec2 p, vec2 size, float shift, vec3 tile, vec3 grout) {
  vec2 id;
  float g = set_grout(p, size, shift, id);
  return mix(tile * (0.95 + 0.07 * set_hash(id)), grout, g);
}
// Planks `plank` cm wide along `p.x`, each its own shade, with grain along them and dark
// seams between them. One noise per pixel: the grain's wobble (the per-pixel budget on
// llvmpipe, docs/rendering.md "Scene sets").
vec3 set_wood(vec2 p, float plank, vec3 light, vec3 dark) {
  float id = floor(p.y / plank);
  float h = set_hash(vec2(id, 7.0));
  float detail = 1.0 - smoothstep(0.3, 0.8, fwidth(p.y) * 1.5);
  float wobble = 2.5 * set_noise(vec2(p.x * 0.04 + h * 19.0, id));
  float rings = fract((p.y + wobble) * 0.8 + h);
  float grain = mix(0.5, smoothstep(0.0, 0.5, rings) * (1.0 - smoothstep(0.5, 1.0, rings)), detail);
  vec3 c = mix(dark, light, clamp(0.45 + 0.45 * grain + 0.3 * (h - 0.5), 0.0, 1.0));
  float across = fract(p.y / plank) * plank;
  float seam = 1.0 - smoothstep(0.0, max(0.12, fwidth(p.y)), min(across, plank - across));
  return c * (1.0 - 0.45 * seam);
}
// Brushed along p.x: fine streaks of slightly different brightness.
vec3 set_steel(vec2 p) {
  float detail = 1.0 - smoothstep(0.2, 0.6, fwidth(p.y) * 2.5);
  float s = set_noise(vec2(p.x * 0.05, p.y * 3.0));
  return vec3(0.60, 0.62, 0.65) * (0.9 + 0.2 * mix(0.5, s, detail));
}
// Paint: flat, a faint shade per 40 cm patch so a wall is not a dead flat colour.
vec3 set_paint(vec2 p, vec3 c) { return c * (0.98 + 0.03 * set_hash(floor(p / 40.0))); }

// The counter top at (x, z): lab tiles or kitchen wood.
vec3 set_top(vec2 p) {
  if (u_set == 1) return set_tiles(p, vec2(10.0), 0.0, vec3(0.88, 0.89, 0.88), vec3(0.60, 0.62, 0.62));
  return set_wood(p, 9.0, vec3(0.82, 0.66, 0.46), vec3(0.56, 0.40, 0.25));
}
// What each of the set's parts (SetPart, set_build.hpp) is made of at surface point p.
vec3 set_material(int part, vec2 p) {
  bool lab = u_set == 1;
  if (part == 0) return lab ? vec3(0.30, 0.31, 0.33) : set_wood(p, 4.0, vec3(0.74, 0.55, 0.35), vec3(0.50, 0.33, 0.18));
  if (part == 1) return lab ? set_tiles(p, vec2(20.0, 10.0), 0.5, vec3(0.90, 0.91, 0.92), vec3(0.74, 0.76, 0.78))
                            : set_tiles(p, vec2(10.0), 0.0, vec3(0.86, 0.79, 0.64), vec3(0.70, 0.65, 0.57));
  if (part == 2) return set_paint(p, lab ? vec3(0.60, 0.67, 0.66) : vec3(0.78, 0.72, 0.62));
  if (part == 3) return vec3(0.10, 0.10, 0.11);
  if (part == 4) return lab ? set_paint(p, vec3(0.40, 0.49, 0.58))
                            : set_wood(p.yx, 12.0, vec3(0.46, 0.30, 0.19), vec3(0.28, 0.17, 0.10));
  return set_steel(p);
}
// The sink `rect` (x0, z0, x1, z1) at p: steel, darker towards its walls (it is let into
// the counter), a drain at its middle; `inside` is 0 outside it.
vec3 set_sink(vec2 p, vec4 rect, out float inside) {
  vec2 lo = rect.xy, hi = rect.zw;
  vec2 d = min(p - lo, hi - p);
  float edge = min(d.x, d.y);
  inside = step(0.0, edge);
  if (edge < 0.0) return vec3(0.0);  // most of the counter: no steel to compute
  vec3 c = set_steel(p) * (0.55 + 0.45 * smoothstep(0.0, 4.0, edge));
  float r = length(p - 0.5 * (lo + hi));
  float drain = 1.0 - smoothstep(2.2, 2.5, r);
  float ring = smoothstep(2.2, 2.5, r) * (1.0 - smoothstep(2.8, 3.1, r));
  return mix(c, vec3(0.08), drain * (0.6 + 0.4 * step(0.5, fract(r * 2.0)))) + 0.15 * ring;
}
)";

// A set's surfaces are flat boxes (and the taps' round tubes), lit per vertex -- exact for a
// flat face -- so each pixel only computes its material; steel adds its highlight per pixel.
// The set covers the whole picture, so a pixel's cost is the frame's (docs/rendering.md).
const char* const kSetVertex = R"(#version 330 core
in vec3 a_pos;
in vec3 a_normal;
uniform mat4 u_viewproj;
uniform vec3 u_to_light;
uniform float u_ambient;
out vec3 v_pos;
out vec3 v_normal;
out float v_light;
void main() {
  v_pos = a_pos;
  v_normal = a_normal;
  v_light = u_ambient + (1.0 - u_ambient) * max(dot(normalize(a_normal), u_to_light), 0.0);
  gl_Position = u_viewproj * vec4(a_pos, 1.0);
}
)";

std::string set_fragment() {
  return std::string("#version 330 core\n") + kSetMaterials + R"(
in vec3 v_pos;
in vec3 v_normal;
in float v_light;
uniform int u_part;
uniform vec3 u_to_light;
uniform vec3 u_eye;
uniform float u_specular;
out vec4 o_color;
void main() {
  vec3 a = abs(v_normal);
  // The face's own plane: horizontal faces by x and z, the others by their run and y.
  vec2 p = a.y > a.x && a.y > a.z ? v_pos.xz : (a.z > a.x ? v_pos.xy : v_pos.zy);
  vec3 c = set_material(u_part, p) * v_light;
  if (u_part == 5) {
    vec3 n = normalize(v_normal);
    vec3 to_eye = normalize(u_eye - v_pos);
    if (dot(n, to_eye) < 0.0) n = -n;
    float x = max(dot(n, normalize(u_to_light + to_eye)), 0.0);
    float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;
    c += vec3(u_specular * x16 * x8);
  }
  o_color = vec4(c, 1.0);
}
)";
}

}  // namespace pourlab::render
