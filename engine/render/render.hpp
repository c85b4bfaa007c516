#pragma once
// The public face of engine/render: one OpenGL 3.3 core renderer that draws a plain
// description of a frame (render::Scene) into pixels, over any of a few GL contexts:
//   * OSMesa        -- offscreen, software; Debian's libosmesa6 (gone from Mesa >= 25.1)
//   * EGL surfaceless -- offscreen where OSMesa is gone (EGL_MESA_platform_surfaceless)
//   * SDL2 window   -- on screen; the view polls its events
//   * null          -- headless: makes nothing, draws nothing
// The renderer always draws into its own framebuffer object, so every context produces the
// same pixels for the same scene; a window then gets a copy of them.
//
// The renderer knows nothing of the liquid world, Lua or tasks: game/view builds the Scene.
// Units cm, world frame y up (docs/conventions.md).
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"

namespace pourlab::render {

/// A context or renderer that cannot work here (no OSMesa, no display, a GL too old); the
/// message says what was tried and what to do instead.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Rgb {
  float r = 0, g = 0, b = 0;
};

/// The colour of liquid of the first kind when a scene names none.
inline constexpr Rgb kDefaultLiquidColour{0.25f, 0.5f, 0.95f};

/// The scene's one light: the direction it travels (towards the floor), which the shadows
/// fall along and which lights the liquid, rims, marks, taps and glass. Also what the
/// renderer uses instead of a Scene::light_direction that does not point down.
inline Eigen::Vector3d default_light_direction() { return {-0.5, -1.0, -0.3}; }

/// One vessel as drawn.
struct VesselDraw {
  const geometry::Shape* shape = nullptr;  // meshes and rim (vessel frame); not owned,
                                           // must outlive the draw
  geometry::Pose pose;
  /// Liquid surface: level H above C along world y (geometry's convention). Drawn when
  /// `volume > 0`; the liquid body is the cavity cut by the plane y = C.y + level.
  double level = 0;
  /// The surface's normal (world, unit): up while it is still; tilted while it sloshes
  /// (docs/slosh.md), when the surface is the plane through C + (0, level, 0) across it.
  Eigen::Vector3d surface_normal = Eigen::Vector3d::UnitY();
  double volume = 0;
  /// Proportion of each liquid kind (index into Scene::kind_colours); need not sum to 1.
  std::vector<double> mix;
  /// docs/model.md 3.2.2: a submerged vessel is full and its surface is not drawn.
  bool submerged = false;
  /// Vessels (indices into Scene::vessels) dipped into this one's liquid: cut out of its
  /// surface (docs/model.md 3.4).
  std::vector<int> dipped;
  bool held = false;
};

/// A flowing body (docs/flow.md) as drawn: its grid, and per cell (index i + nx * j) the
/// world height of its surface, NaN where the cell is dry or a wall; drawn in its mix's
/// colour as a height-field mesh.
struct BodyDraw {
  int nx = 0, nz = 0;
  double cell = 1;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // lowest x and z; y the floor
  std::vector<double> surface;
  std::vector<double> mix;  // cc per kind (index into Scene::kind_colours)
};

/// A mark on a vessel's wall: a ring at height `height` along the vessel's own y axis
/// (vessel frame, relative to C) with a label beside it.
struct MarkDraw {
  int vessel = 0;
  double height = 0;
  std::string label;
};

/// Graduations printed on a vessel's wall: a short arc at each height (vessel frame, along
/// its own y axis, relative to C) on the vessel's front (its +z side, so they turn with it),
/// each with its label (empty = a minor tick, drawn shorter and without a number).
struct GraduationDraw {
  int vessel = 0;
  std::vector<double> heights;
  std::vector<std::string> labels;  // as long as heights
};

/// A spot on the floor or counter where a vessel is to go: a ring lying at `position` (its
/// centre, world) of `radius`, drawn like a mark, its label beside it like a mark's.
struct PlaceDraw {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 6;
  std::string label;
};

struct TapDraw {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();   // the nozzle's mouth
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitY();  // initial velocity direction
  double radius = 1;
  int kind = 0;
};

struct Camera {
  Eigen::Vector3d eye{0, 30, 60};
  Eigen::Vector3d target{0, 0, 0};
  double fov_y_deg = 45;
};

struct Floor {
  double y = 0;
  Eigen::Vector2d centre{0, 0};  // x, z
  double half_size = 60;        // the floor square's half side (cm)
};

/// The level indicator of the held vessel (a bubble level in the HUD).
struct LevelIndicator {
  bool shown = false;
  geometry::Orientation orientation;
};

/// How a card's headline is coloured: a pass in green, a miss in red, anything else neutral.
enum class Tone { neutral, good, bad };

/// A curve over the card's table: the target's volume against time, with its mark.
struct CardPlot {
  std::vector<double> t, value;  // seconds, cc (same length)
  double mark = 0;               // drawn as a dashed line; 0 = none
  std::string label;             // e.g. "beaker (cc) against time (s)"
  bool hide_scale = false;       // no volume figure on the axis (hidden volumes): the mark only
};

/// A screen drawn over the dimmed scene -- the start card, the result -- as plain text the
/// view fills: the renderer lays it out (wraps paragraphs to the card's width, aligns the
/// table's columns), so the same card reads the same at any window size.
struct Card {
  std::string kicker;                   // small, above the headline: the exercise's title
  std::string headline;                 // large: "Passed", "Not passed", the title
  Tone tone = Tone::neutral;
  std::string headline_note;            // beside the headline: "82 / 100"
  std::vector<std::string> paragraphs;  // wrapped to the card; "Label: text" bolds nothing
  /// An aligned table: a header and rows of three columns (item | measured | points); a row
  /// marked lost is tinted so the eye goes to what cost points.
  std::vector<std::string> table_header;
  std::vector<std::vector<std::string>> table;
  std::vector<bool> table_lost;
  std::string hints_title;              // e.g. "How to do better"
  std::vector<std::string> hints;       // one bullet each, wrapped
  std::optional<CardPlot> plot;
  std::vector<std::string> notes;       // small lines at the card's foot ("previous best ...")
};

struct Image;

/// One exercise of the menu, drawn as a card in a column at the left (the chosen one's scene
/// is the picture behind them).
struct MenuItem {
  std::string title;
  std::string brief;   // wrapped to at most three lines
  std::string stats;   // e.g. "best 82 / 100 in 3 attempts"; empty = none
  bool chosen = false;
  bool broken = false;  // the task does not load: drawn in red
  bool passed = false;  // passed in its course: a tick at the card's right
  bool locked = false;  // locked in its course: drawn muted
  /// The exercise's scene as it starts (Display::picture), drawn at the card's left; none =
  /// an empty slot when another card has a picture (the column stays aligned), else no slot.
  std::shared_ptr<const Image> picture;
};

/// The room around the exercise (docs/rendering.md, "Scene sets"): none is the grey floor
/// with its grid; a lab bench and a kitchen counter are simple boxes with textures computed
/// in the shaders (tiles, wood, brushed steel). Drawing only: the floor's height stays the
/// world's, so no set changes what the liquid does.
enum class SetKind { none, lab, kitchen };

/// A basin let into the counter top (world x, z; empty when x0 >= x1): brushed steel with a
/// drain, under the taps, still darkened by the shadows.
struct Sink {
  double x0 = 0, z0 = 0, x1 = 0, z1 = 0;
  bool empty() const { return !(x0 < x1 && z0 < z1); }
};

/// Where the set stands. Its counter top is the floor plane (Scene::floor.y), from the
/// splashback at z = back_z to the front edge at z = front_z, from x0 to x1; the cabinets
/// hang below the front edge. The view fits these to the world (game/view).
struct SetDraw {
  SetKind kind = SetKind::none;
  double x0 = -150, x1 = 150;
  double back_z = -40, front_z = 20;
  Sink sink;
};

/// A cue on the tap that runs next (catch: "which tap now?"): a ring pulsing round its
/// mouth on the screen and a label beside it.
struct TapCue {
  int tap = -1;        // index into Scene::taps; -1 = no cue
  std::string label;   // e.g. "next in 1.2 s"
  double phase = 0;    // 0..1: where the pulse is (the ring grows and fades over one period)
};

/// A banner at the top centre over whatever screen is up, for what stops the exercise
/// without the trainee asking (a lost tracker, an unplugged gamepad): a warning sign, the
/// headline in large type ("Tracker lost"), the device's reason, what happens next.
struct Alert {
  std::string headline;
  std::string reason;  // the input's own message, wrapped to the banner
  std::string note;    // e.g. "The exercise waits, and goes on by itself when it is back."
};

/// How the two eyes' pictures make one frame (docs/rendering.md, "Stereo").
enum class StereoMode {
  off,           // one picture from Scene::camera, exactly as without stereo
  anaglyph,      // red/cyan: the left eye's red channel, the right eye's green and blue
  side_by_side,  // the left eye in the left half, the right in the right half (half width each)
};

/// The viewer in front of the physical screen, for stereo and head-coupled perspective.
/// The screen is a window into the scene: its rectangle stands at Scene::camera.target,
/// facing the camera, as large as the mono picture is at the target's depth; the viewer's
/// eyes stand in front of it as the real eyes stand in front of the real screen (scaled by
/// the ratio of the two rectangles), and each eye looks through it with an off-axis
/// frustum (Bourke's parallel axis asymmetric frustum): a point on the screen's plane has
/// no parallax. Lengths in cm of the real world.
struct StereoView {
  StereoMode mode = StereoMode::off;
  double eye_separation_cm = 6.3;   // between the pupils (an adult's mean)
  double screen_width_cm = 53.1;    // the picture as it is shown (a 24-inch 16:9 monitor)
  double screen_height_cm = 29.9;
  double viewing_distance_cm = 60;  // from the eyes to the screen
  /// Head-coupled perspective ("fish tank"): the midpoint between the eyes in the screen's
  /// frame (cm; origin the screen's centre, x right, y up, z towards the viewer), from a
  /// tracker station on the head; none = (0, 0, viewing_distance_cm).
  std::optional<Eigen::Vector3d> head;
  /// True when the picture is not the plain camera's (a stereo mode, or a tracked head).
  bool active() const { return mode != StereoMode::off || head.has_value(); }
};

/// A whole frame, as plain data.
struct Scene {
  std::vector<VesselDraw> vessels;
  std::vector<BodyDraw> bodies;  // none in a scene without a flowing body
  /// Falling particles (world, cm) and their kinds; `kinds` is empty or as long as positions.
  std::vector<Eigen::Vector3f> particles;
  std::vector<std::uint8_t> kinds;
  /// Radius drawn for one particle: a droplet of 1/N cc, r = (3 / (4 pi N))^(1/3).
  double particle_radius = 0.29;
  std::vector<TapDraw> taps;
  std::vector<MarkDraw> marks;
  std::vector<GraduationDraw> graduations;
  std::vector<PlaceDraw> places;
  /// Colour of each liquid kind (index = the kind, as in `kinds` and VesselDraw::mix): any
  /// number of them; a particle whose kind has no entry here is drawn grey.
  std::vector<Rgb> kind_colours = std::vector<Rgb>(1, kDefaultLiquidColour);
  Floor floor;
  SetDraw set;  // the room around it: none = the bare floor
  Camera camera;
  /// Stereo and head-coupled viewing; off = the camera's one picture (as before).
  StereoView stereo;
  /// Direction the light travels (towards the floor); shadows fall along it. Any length; one
  /// whose y is not below -0.05 (its shadows would not reach the floor) is replaced by
  /// default_light_direction().
  Eigen::Vector3d light_direction = default_light_direction();
  LevelIndicator level;
  /// HUD text (top left, top right, centre bottom large); UTF-8, one line each.
  std::vector<std::string> hud_left;
  std::vector<std::string> hud_right;
  std::string banner;
  TapCue tap_cue;
  /// A lost input's banner (drawn over the card and the menu too); none = nothing lost.
  std::optional<Alert> alert;
  /// The screen card (start, result), drawn centred over the dimmed scene; none = play.
  std::optional<Card> card;
  /// The keys of this screen, one line along the bottom edge ("space: pause   esc: ...").
  std::string footer;
  /// Large text at the top centre for the whole session (e.g. "DEMO"); empty = none.
  std::string tag;
  /// The menu of exercises (heading and cards); empty = not the menu.
  std::string menu_heading;
  std::vector<MenuItem> menu;
  /// The controls overlay (`?`): lines drawn in a panel over everything; empty = hidden.
  std::vector<std::string> help;
  /// The author's console (F2): the task's newest print() lines in a small panel at the
  /// bottom (left, else right, whichever covers no vessel); empty = hidden.
  std::vector<std::string> console;
};

/// A picture, rows top first, RGBA 8-bit.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
  std::array<std::uint8_t, 4> at(int x, int y) const {
    const auto* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
};

/// The picture at half its width and height (rounded down, at least 1 x 1), each pixel the
/// mean of the 2 x 2 it covers: a picture drawn at twice the size it is shown at, antialiased.
Image half_size(const Image& image);

/// Writes PNG; throws RenderError naming the file when it cannot be written.
void write_png(const std::string& path, const Image& image);
/// Reads PNG (any channel count, converted to RGBA); throws RenderError naming the file.
Image read_png(const std::string& path);

/// A GL context (one small interface per backend).
class Context {
 public:
  virtual ~Context() = default;
  /// "OSMesa", "EGL surfaceless", "SDL2 window", "null".
  virtual std::string name() const = 0;
  /// False for the null context: nothing can be drawn.
  virtual bool can_draw() const = 0;
  virtual void make_current() = 0;
  virtual void* proc(const char* name) const = 0;
  /// A window's drawable size in pixels; an offscreen context reports 0 x 0.
  virtual void drawable_size(int& width, int& height) const = 0;
  /// Shows the default framebuffer (window only; a no-op offscreen).
  virtual void swap() = 0;
  /// Asks that swap() wait for the display's vertical refresh (vsync); true when the driver
  /// gives it. Offscreen there is nothing to wait for: false.
  virtual bool set_vsync(bool /*on*/) { return false; }
  /// The display's refresh rate in Hz when known (a window), else 0.
  virtual int refresh_hz() const { return 0; }
};

std::unique_ptr<Context> make_osmesa_context();   // throws RenderError when unavailable
std::unique_ptr<Context> make_egl_context();      // throws RenderError when unavailable
/// OSMesa first, then EGL surfaceless; the error lists why each failed.
std::unique_ptr<Context> make_offscreen_context();
/// An SDL2 window (resizable) with a GL 3.3 core context; throws RenderError without a display.
std::unique_ptr<Context> make_window_context(const std::string& title, int width, int height);
std::unique_ptr<Context> make_null_context();
/// True when the EGL backend was built (the headers existed).
bool egl_built();

/// How falling liquid (the particles) and the resting liquid's surface are drawn
/// (docs/rendering.md, "The liquid's look"):
///   fluid -- screen-space fluid: the particles' sphere depths smoothed into one surface,
///            shaded with Fresnel reflection, refraction of what lies behind and absorption
///            by thickness in the kind's colour; the resting surface in the same material
///   beads -- each particle a shaded sphere sprite, the surface plainly lit (the look before)
/// Drawing only: neither changes anything the world computes.
enum class LiquidLook { fluid, beads };

/// Where the time of one draw went (ms, wall clock).
struct DrawStats {
  double geometry_ms = 0;  // CPU: clipping, meshes, uploads
  double gpu_ms = 0;       // GL calls up to glFinish
  double readback_ms = 0;  // glReadPixels (offscreen pictures)
};

class Renderer {
 public:
  /// Loads GL through `context` (which must outlive the renderer) and builds shaders, the
  /// font atlas (DejaVu Sans from fonts-dejavu-core) and buffers.
  explicit Renderer(Context& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `scene` into the renderer's framebuffer at width x height.
  void draw(const Scene& scene, int width, int height);
  /// The pixels of the last draw.
  Image read();
  /// The same into `out`, reusing its storage: a caller that keeps one Image for every
  /// frame (a video, a frame sequence) saves the page faults of a fresh 3.7 MB buffer per
  /// 1280x720 frame, which cost more than glReadPixels itself on this machine.
  void read(Image& out);
  /// Multisample antialiasing of edges (rims, marks, silhouettes): `samples` per pixel, 0 or
  /// 1 = off (the default), otherwise rounded down to what the GL offers (llvmpipe: 4).
  /// Costs frame time: see docs/rendering.md.
  void set_samples(int samples);
  /// The samples per pixel in use (1 = no antialiasing).
  int samples() const;
  /// How the liquid is drawn from the next draw on (default LiquidLook::fluid).
  void set_liquid_look(LiquidLook look);
  LiquidLook liquid_look() const;
  /// Copies the last draw to the context's default framebuffer (scaled to fit) and swaps.
  void present_to_window();
  const DrawStats& stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Radius of a droplet of 1/N cc: (3 / (4 pi N))^(1/3) cm.
double droplet_radius(double particles_per_cc);

}  // namespace pourlab::render
