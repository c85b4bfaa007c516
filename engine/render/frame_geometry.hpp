#pragma once
// The CPU half of a frame: everything the GL passes (gpu_passes.hpp) draw, computed from the
// Scene and the picture size alone -- every triangle in world coordinates in one buffer with
// a range per draw, the particles as uploaded, the camera's matrices, the one light, the
// rectangle of the floor that shadows can reach (world units and shadow-mask texels), the
// liquid colours and the labels beside marks. A pure function (no GL, no state), so tests
// check it directly. Private to engine/render.
#include <Eigen/Core>

#include <array>
#include <vector>

#include "render/hud_build.hpp"
#include "render/screen_box.hpp"
#include "render/mesh_build.hpp"
#include "render/render.hpp"
#include "render/set_build.hpp"
#include "render/stereo_view.hpp"

namespace pourlab::render {

/// Shadow mask texels per side (0.35 cm at a 45 cm half floor).
constexpr int kShadowMaskTexels = 256;
/// The smallest side of a droplet's square in the shadow mask (texels; see ShadowGeometry).
constexpr float kDropShadowTexels = 4.0f;
/// The most droplets drawn into the shadow mask: a texel saturates at one droplet, so
/// beyond a few thousand more of them only cost time (llvmpipe's per-point work).
constexpr int kMaskDroplets = 2000;
/// Entries of the particles' colour table: every value a particle's kind (std::uint8_t)
/// can take, so every kind the liquid world allows (255) has its own colour.
constexpr int kKindTableSize = 256;
/// Colour of a particle whose kind has no entry in Scene::kind_colours.
constexpr Rgb kUnknownKindColour{0.6f, 0.6f, 0.6f};

/// A run of vertices in FrameGeometry::triangles (three per triangle).
struct Range {
  int first = 0;
  int count = 0;
};

/// A rectangle of the floor, [x0, x1] x [z0, z1] in world x and z.
struct FloorRect {
  float x0 = 0, z0 = 0, x1 = 0, z1 = 0;
  bool empty() const { return !(x0 < x1 && z0 < z1); }
};

/// One vessel's draws. Ranges are empty (count 0) for what is not drawn: all of them
/// without a shape, body and cap without liquid, the cap when submerged, the cut without
/// dipped vessels.
struct VesselGeometry {
  Range wall;  // the outer mesh: glass, and a shadow caster
  Range rim;   // the mouth as an eye-facing ribbon
  Range body;  // the cavity below the liquid's plane
  Range cap;   // the liquid's surface
  Range cut;   // footprints of the vessels dipped into it, stencilled out of the cap
  Rgb body_colour, cap_colour;  // the mix's colour as the body and the surface are lit
  Rgb colour;                   // the mix's colour itself (the fluid look's surface material)
  float bottom_y = 0;           // the lowest point of the liquid's body (world y)
  bool held = false;            // drawn in the held vessel's colours
};

/// The shadow mask's part of the frame: casters (vessel walls, taps, droplets) are projected
/// along `light` onto the floor square, which the mask covers.
struct ShadowGeometry {
  Eigen::Vector3f light = Eigen::Vector3f::Zero();  // unit; the direction light travels
  float floor_y = 0, centre_x = 0, centre_z = 0, half = 0;  // the floor square
  float texel_cm = 0;
  /// The rectangle shadows can reach, snapped out to texel edges; empty = no shadow at all
  /// (no caster above the floor, or all of them off the square).
  FloorRect rect;
  int x0 = 0, z0 = 0, x1 = 0, z1 = 0;  // `rect` in mask texels, [0, kShadowMaskTexels]
  /// A droplet's square in the mask: its diameter, at least kDropShadowTexels.
  float droplet_texels = 0;
  /// Every k-th droplet goes into the mask (at most kMaskDroplets of them): k and how many.
  int droplet_stride = 1;
  int droplets = 0;
};

/// A falling droplet is splatted this much larger than its own radius in the fluid look, so
/// that droplets a stream holds a radius or two apart merge into one surface (and a lone
/// drop stays a round drop, a little larger than its bead).
constexpr float kFluidSplatScale = 1.6f;
/// The most particles the fluid look's thickness pass splats (every k-th, each standing for
/// k): thickness is a soft quantity, and llvmpipe pays per point.
constexpr int kFluidThicknessSplats = 5000;

/// The fluid look's part of the frame (fluid_pass.hpp).
struct FluidGeometry {
  /// The splats' box in frame pixels, GL's rows (bottom up), [x0, x1) x [y0, y1); empty when
  /// no particle is in front of the eye. Every pass of the fluid look draws only inside it.
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float radius = 0;     // a splat's radius (cm): the droplet's times kFluidSplatScale
  float radius_px = 0;  // ... in frame pixels at clip depth w = 1
  /// The thickness pass splats every thin_stride-th particle, thin_count of them.
  int thin_stride = 1, thin_count = 0;
  bool empty() const { return !(x0 < x1 && y0 < y1); }
};

/// A flowing body's surface (one per Scene::bodies): its wet cells' height field, and the
/// liquid's sides along the basin's edges, in one colour.
struct BodyGeometry {
  Range surface;
  Rgb colour;
};

struct FrameGeometry {
  int width = 0, height = 0;
  Triangles triangles;  // every triangle of the frame, world coordinates
  std::vector<VesselGeometry> vessels;  // one per Scene::vessels, same order
  std::vector<BodyGeometry> bodies;     // one per Scene::bodies
  Range taps, marks;
  Range graduations;  // the printed graduations' ticks (drawn with the marks, in white)
  /// The scene set (none: all empty): one range per SetPart, and the sink laid into the
  /// counter top (x0, z0, x1, z1; x0 >= x1 = none), which the floor program draws.
  SetKind set = SetKind::none;
  std::array<Range, kSetParts> set_parts{};
  std::array<float, 4> sink{0, 0, 0, 0};
  /// The floor square as a 3 x 3 grid of cells around the shadows' rectangle: the middle
  /// cell is drawn with the shadow mask, the eight others without; floor_bare follows
  /// floor_shaded in the buffer (a set's still picture draws both as one range).
  Range floor_shaded, floor_bare;
  std::vector<float> particles;  // x, y, z, kind for each particle, as uploaded
  int particle_count = 0;
  float particle_radius_px = 0;  // a droplet's radius in pixels at clip depth w = 1
  /// The particles' colour table: kKindTableSize RGB triples, Scene::kind_colours and then
  /// kUnknownKindColour.
  std::vector<float> kind_table;
  FluidGeometry fluid;
  /// Stereo (not off): the fluid look's part for each eye, its box from that eye's
  /// view-projection on that eye's picture (the whole width in an anaglyph, one half side by
  /// side); the renderer swaps each in for `fluid` while it draws that eye.
  std::array<FluidGeometry, 2> eye_fluid{};
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f view_projection = Eigen::Matrix4f::Identity();
  /// Stereo (Scene::stereo): the mode, and the left and right eyes' cameras; eye, view and
  /// projection above are then the centre eye's (the HUD's labels and boxes, the ribbons'
  /// facing), and the renderer swaps each eye's in for its pictures.
  StereoMode stereo = StereoMode::off;
  std::array<EyeCamera, 2> eyes{};
  /// The colour channels (r, g, b, a) the passes draw into: all of them, except while an
  /// anaglyph's eye is drawn (the left eye red, the right eye green and blue). A pass that
  /// masks colour off for a while restores this, not all four.
  std::array<bool, 4> colour_mask{true, true, true, true};
  ShadowGeometry shadow;
  std::vector<ScreenLabel> labels;  // beside the marks (window pixels)
  /// Where each vessel's outer mesh lands on the screen (window pixels; empty when it is
  /// behind the eye or has no shape): the HUD keeps its panels off these.
  std::vector<ScreenBox> vessel_boxes;
  Triangles scratch;  // build_frame_geometry's working storage, kept with the rest
};

/// Fills `out` for `scene` drawn at width x height (both > 0), reusing its storage: the
/// renderer keeps one FrameGeometry for every frame (fresh multi-megabyte vectors cost
/// their page faults again each frame).
void build_frame_geometry(const Scene& scene, int width, int height, FrameGeometry& out);
/// The same into a new FrameGeometry (for tests).
FrameGeometry frame_geometry(const Scene& scene, int width, int height);

/// The direction the scene's light travels, unit length: Scene::light_direction, or the
/// default light (render.hpp) when its y is not below -0.05 (shadows along it would not
/// reach the floor).
Eigen::Vector3f light_direction(const Scene& scene);
/// Where the shadow of p falls on the floor at height floor_y along the light L (unit, L.y
/// < 0): q = p - L (p.y - floor_y) / L.y, as (x, z).
Eigen::Vector2f shadow_on_floor(const Eigen::Vector3f& p, const Eigen::Vector3f& light, float floor_y);

/// A mix's colour: sum_k p_k c_k / sum_k p_k over the kinds that have a colour; the first
/// kind's colour when nothing is mixed.
Rgb liquid_colour(const VesselDraw& vessel, const std::vector<Rgb>& kind_colours);
/// The same for a mix alone.
Rgb mix_colour(const std::vector<double>& mix, const std::vector<Rgb>& kind_colours);

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target);
Eigen::Matrix4f perspective(float fov_y, float aspect, float znear, float zfar);

}  // namespace pourlab::render
