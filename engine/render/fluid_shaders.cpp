// GLSL of the fluid look (fluid_shaders.hpp), after van der Laan, Green and Sainz, "Screen
// Space Fluid Rendering with Curvature Flow" (2009): the particles' nearest depth, smoothed
// so neighbouring spheres read as one surface, normals from it, and a thickness that sets
// how much of the liquid's colour shows. Their paper smooths by curvature flow; here a
// separable bilateral filter does (docs/rendering.md, "The liquid's look", says why).
#include "render/fluid_shaders.hpp"

namespace pourlab::render {

namespace {

// The liquid's material, shared by the stream and the resting surface: the scene's light
// (u_to_light, world) and a room around it for the reflection.
//   * Fresnel by Schlick's approximation, F = F0 + (1 - F0) (1 - cos)^5, F0 = 0.02 (water
//     against air, ((1.33 - 1) / (1.33 + 1))^2): face-on the liquid shows what is in it,
//     at grazing angles (a stream's edges) it mirrors the room, which is what makes a rope
//     of water read as round and glossy.
//   * The reflection: the room as a gradient, the floor's grey below, the walls at the
//     horizon and a light ceiling above, plus the scene's light as a Blinn-Phong highlight
//     (x^48 and a broad x^8 by squaring: pow costs llvmpipe an exp2/log2 pair per pixel),
//     and a second from a key light that turns with the eye (u_key, fluid_pass.cpp): the
//     scene's light is high above, and a vertical stream would never show it, where a real
//     one glints with the room's lamps and windows.
//   * Beer-Lambert absorption: white light crossing kAbsorbCm of liquid keeps the kind's
//     colour c, so sigma = -ln c / kAbsorbCm per channel and what lies behind comes
//     through as behind * exp(-sigma * path).
//   * In-scattering: a coloured liquid (the kinds are dyed, so a trainee sees them) glows in
//     its own colour, lit by the light, in proportion 1 - exp(-path / kCloudCm): a thin
//     film or a sparse drop shows the floor through it tinted, a thick rope its colour.
const char* const kLiquidMaterial = R"(
uniform vec3 u_to_light;
uniform vec3 u_key;
const float kAbsorbCm = 1.0;
const float kCloudCm = 3.0;
vec3 liquid_room(vec3 r) {
  vec3 below = vec3(0.55, 0.55, 0.55), horizon = vec3(0.72, 0.74, 0.78), above = vec3(0.90, 0.93, 0.97);
  return r.y < 0.0 ? mix(horizon, below, smoothstep(0.0, -0.5, r.y)) : mix(horizon, above, smoothstep(0.0, 0.6, r.y));
}
vec3 liquid_shade(vec3 n, vec3 to_eye, vec3 colour, vec3 behind, float path) {
  float m = 1.0 - clamp(dot(n, to_eye), 0.0, 1.0);
  float m2 = m * m;
  float fresnel = 0.02 + 0.98 * m2 * m2 * m;
  vec3 r = reflect(-to_eye, n);
  float s = max(dot(n, normalize(u_to_light + to_eye)), 0.0);
  float k = max(dot(n, normalize(u_key + to_eye)), 0.0);
  float s2 = s * s, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8, s32 = s16 * s16;
  float k2 = k * k, k4 = k2 * k2, k8 = k4 * k4, k16 = k8 * k8, k32 = k16 * k16;
  vec3 sigma = -log(clamp(colour, vec3(0.02), vec3(0.98))) / kAbsorbCm;
  vec3 transmitted = behind * exp(-sigma * path);
  float cloud = 1.0 - exp(-path / kCloudCm);
  vec3 body = colour * (0.5 + 0.5 * max(dot(n, u_to_light), 0.0));
  vec3 refracted = mix(transmitted, body, cloud);
  return mix(refracted, liquid_room(r), fresnel) + vec3(0.9 * s32 * s16 + 0.1 * s8 + 0.55 * k32 + 0.1 * k8);
}
)";

}  // namespace

// A splat's size: a sphere of radius r at clip depth w covers r * P11 * (height / 2) / w
// pixels of radius (u_radius_px = r P11 height / 2, for the target's height). The colour
// (FLUID_COLOUR) is read only by the thickness pass: the depth pass skips the texel fetch.
const char* const kFluidSplatVertex = R"(
in vec3 a_pos;
in float a_kind;
uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_radius_px;
uniform sampler2D u_kinds;
out float v_depth;
out vec3 v_color;
void main() {
  vec4 e = u_view * vec4(a_pos, 1.0);
  gl_Position = u_projection * e;
  v_depth = -e.z;
  gl_PointSize = clamp(2.0 * u_radius_px / max(gl_Position.w, 1e-3), 1.0, 64.0);
#ifdef FLUID_COLOUR
  v_color = texelFetch(u_kinds, ivec2(int(clamp(a_kind, 0.0, 255.0)), 0), 0).rgb;
#else
  v_color = vec3(0.0);
#endif
}
)";

// The sphere's front at this pixel of the sprite: its centre's depth less r sqrt(1 - d^2).
// Blended with GL_MIN, so each texel keeps the nearest sphere (no depth buffer needed).
const char* const kFluidDepthFragment = R"(#version 330 core
in float v_depth;
in vec3 v_color;
uniform float u_radius;
out vec4 o_depth;
void main() {
  vec2 d = gl_PointCoord * 2.0 - 1.0;
  float rr = dot(d, d);
  if (rr > 1.0) discard;
  o_depth = vec4(v_depth - u_radius * sqrt(1.0 - rr));
}
)";

// The sphere's chord along the view ray, 2 r sqrt(1 - d^2), times u_weight (a thinned set
// of particles stands for k of them each), in rgb weighted by the kind's colour, so the
// composite reads the mean colour of what the ray crosses as rgb / a.
const char* const kFluidThicknessFragment = R"(#version 330 core
in float v_depth;
in vec3 v_color;
uniform float u_radius;
uniform float u_weight;
out vec4 o_thickness;
void main() {
  vec2 d = gl_PointCoord * 2.0 - 1.0;
  float rr = dot(d, d);
  if (rr > 1.0) discard;
  float t = 2.0 * u_radius * sqrt(1.0 - rr) * u_weight;
  o_thickness = vec4(v_color * t, t);
}
)";

const char* const kFluidScreenVertex = R"(#version 330 core
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

// One direction (u_dir) of a bilateral filter: a Gaussian in pixels whose width follows a
// splat's size at this depth (sigma = its radius, 7 taps a side spaced to reach 2.8
// sigma), times a Gaussian in depth (u_sigma_z cm), so a neighbour of another layer -- the
// far side of a stream seen through a gap, a drop in front of it -- does not blur into this
// one. Texels no splat covers are neither changed nor read: the silhouette stays exactly
// the splats', which is what keeps drops round and a stream's edge sharp.
const char* const kFluidSmoothFragment = R"(#version 330 core
uniform sampler2D u_depth;
uniform ivec4 u_area;  // the texels cleared this frame: x0, y0, x1, y1 (inclusive)
uniform ivec2 u_dir;
uniform float u_radius_px;
uniform float u_sigma_z;
out vec4 o_depth;
const float kFar = 5000.0;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float z = texelFetch(u_depth, p, 0).r;
  if (z >= kFar) { o_depth = vec4(z); return; }
  float sigma = clamp(u_radius_px / z, 0.6, 8.0);
  float spacing = max(1.0, sigma * 0.4);
  float a = 0.5 / (sigma * sigma), b = 0.5 / (u_sigma_z * u_sigma_z);
  float sum = z, weights = 1.0;
  for (int i = 1; i <= 7; ++i) {
    float x = float(i) * spacing;
    float wx = exp(-x * x * a);
    ivec2 off = u_dir * int(x + 0.5);
    for (int side = -1; side <= 1; side += 2) {
      float d = texelFetch(u_depth, clamp(p + side * off, u_area.xy, u_area.zw), 0).r;
      float w = d < kFar ? wx * exp(-(d - z) * (d - z) * b) : 0.0;
      sum += w * min(d, kFar);
      weights += w;
    }
  }
  o_depth = vec4(sum / weights);
}
)";

// Normals from the smoothed depth: each texel's eye-space point, and of the two one-sided
// differences along x (and y) the one with the smaller depth step (van der Laan et al.: the
// other may cross a silhouette). Written as (n.x, n.y, depth, 1) in half floats (depth to
// 0.03 cm at 50 cm, far finer than a splat), premultiplied by the
// coverage 1, 0 where no splat is: bilinear filtering in the composite then gives a smooth
// normal, depth and coverage across the target's half-resolution texels, and the silhouette
// a soft two-pixel edge. n.z >= 0 (the surface faces the eye) follows from n.x, n.y.
const char* const kFluidNormalFragment = R"(#version 330 core
uniform sampler2D u_depth;
uniform vec2 u_focal;   // P00, P11
uniform vec2 u_skew;    // P02, P12: an eye's off-axis frustum (0 for the mono camera's)
uniform vec2 u_size;    // the target's texels
uniform ivec4 u_area;   // the texels cleared this frame: x0, y0, x1, y1 (inclusive)
out vec4 o_surface;
const float kFar = 5000.0;
vec3 eye_point(ivec2 q, float z) {
  vec2 ndc = (vec2(q) + 0.5) / u_size * 2.0 - 1.0;
  return vec3((ndc + u_skew) * z / u_focal, -z);
}
float depth_at(ivec2 q) { return texelFetch(u_depth, clamp(q, u_area.xy, u_area.zw), 0).r; }
vec3 along(ivec2 p, float z, vec3 c, ivec2 step) {
  float zf = depth_at(p + step), zb = depth_at(p - step);
  bool f = zf < kFar, b = zb < kFar;
  if (f && (!b || abs(zf - z) <= abs(z - zb))) return eye_point(p + step, zf) - c;
  if (b) return c - eye_point(p - step, zb);
  return eye_point(p + step, z) - c;  // a lone texel: facing the eye
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float z = depth_at(p);
  if (z >= kFar) { o_surface = vec4(0.0); return; }
  vec3 c = eye_point(p, z);
  vec3 n = normalize(cross(along(p, z, c, ivec2(1, 0)), along(p, z, c, ivec2(0, 1))));
  if (n.z < 0.0) n = -n;
  o_surface = vec4(n.xy, z, 1.0);
}
)";

// The composite, at the frame's resolution over the fluid's box: coverage, normal and depth
// from the normals' target (bilinear), thickness and colour from the thickness target, what
// lies behind from a copy of the frame so far offset along the normal (refraction), and the
// depth written so the frame's depth test hides the stream behind a vessel's liquid or wall
// (and the glass drawn after it blends over it). P22, P23 turn eye depth into window depth.
std::string fluid_composite_fragment() {
  return std::string("#version 330 core\n") + kLiquidMaterial + R"(
uniform sampler2D u_surface;
uniform sampler2D u_thickness;
uniform sampler2D u_scene;
uniform vec2 u_inv_size;
uniform vec2 u_origin;       // the frame's corner in the framebuffer (the viewport's)
uniform vec4 u_projection;   // P00, P11, P22, P23
uniform vec2 u_skew;         // P02, P12: an eye's off-axis frustum (0 for the mono camera's)
uniform mat3 u_eye_to_world;
uniform vec3 u_fallback;     // the colour where no thinned thickness splat landed
uniform float u_min_path;
out vec4 o_color;
void main() {
  vec2 uv = (gl_FragCoord.xy - u_origin) * u_inv_size;
  vec4 s = texture(u_surface, uv);
  if (s.a < 0.25) discard;
  vec2 nxy = s.rg / s.a;
  float z = s.b / s.a;
  vec3 n = vec3(nxy, sqrt(max(1.0 - dot(nxy, nxy), 0.0)));
  vec4 th = texture(u_thickness, uv);
  vec3 colour = th.a > 1e-4 ? th.rgb / th.a : u_fallback;
  // The splats' summed thickness over-counts where they overlap (a dense stream's splats
  // lie many deep): saturated at kPathCm, so a rope is about as deep as it is wide and its
  // thin edges keep their thinness.
  const float kPathCm = 2.5;
  float path = kPathCm * (1.0 - exp(-max(th.a, u_min_path) / kPathCm));
  vec3 p = vec3((uv * 2.0 - 1.0 + u_skew) * z / u_projection.xy, -z);
  vec3 to_eye = normalize(-p);
  vec3 behind = texture(u_scene, uv + n.xy * 0.025 * min(path, 2.0)).rgb;
  o_color = vec4(liquid_shade(u_eye_to_world * n, u_eye_to_world * to_eye, colour, behind, path),
                 smoothstep(0.25, 0.65, s.a));
  gl_FragDepth = (u_projection.z * -z + u_projection.w) / z * 0.5 + 0.5;
}
)";
}

// The resting surface: its depth above the liquid's lowest point (u_bottom_y), along the ray
// refracted into it (Snell, 1 / 1.33: sin^2 t = (1 - cos^2 i) / 1.77), is the path to the
// bottom and back up to the eye taken once -- the vessel's bottom (u_behind) shows through
// a shallow liquid tinted, a deep one shows its colour.
std::string liquid_surface_fragment() {
  return std::string("#version 330 core\n") + kLiquidMaterial + R"(
in vec3 v_pos;
in vec3 v_normal;
uniform vec3 u_eye;
uniform vec3 u_colour;
uniform vec3 u_behind;
uniform float u_bottom_y;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 to_eye = normalize(u_eye - v_pos);
  float ci = clamp(dot(n, to_eye), 0.0, 1.0);
  float ct = sqrt(1.0 - (1.0 - ci * ci) / 1.77);
  float path = max(v_pos.y - u_bottom_y, 0.0) / ct;
  o_color = vec4(liquid_shade(n, to_eye, u_colour, u_behind, path), 1.0);
}
)";
}

}  // namespace pourlab::render
