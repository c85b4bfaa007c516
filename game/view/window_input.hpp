#pragma once
// The window's events and the `mouse` and `gamepad` pose inputs they feed. The Display polls
// SDL on its own thread (the one that draws) and writes a small shared state under a mutex;
// the inputs read it in sample() on the simulation thread and never wait for events.
//
// mouse:   left-drag moves the held vessel in the horizontal plane (x right, z towards the
//          viewer), the wheel raises and lowers it, right-drag or the arrow keys tilt it
//          (theta about z, phi about x), l levels it.
// gamepad: the left stick moves it in the horizontal plane, the right stick tilts it, the
//          triggers raise and lower it, A levels it.
// gyro:    the gamepad held like a cup: its own attitude (gyroscope and accelerometer) is
//          the vessel's; the sticks and triggers move it as for the gamepad; a click of the
//          left stick re-centres the heading.
// A task's controls (scripts/README.md, "Controls"; the ? overlay lists them), by their
// order (sorted by name): analog 1 opens with ] and closes with [ (0.02 a press, 0.1 with
// shift) or ctrl+wheel, and follows the gamepad's right trigger while it is pressed;
// analog 2 the same with ' and ; , shift+wheel and the left trigger (with analog controls
// the gamepad raises and lowers the vessel with the shoulder buttons instead). Buttons 1-3
// are held down with b, n and m, or with the gamepad's X, Y and d-pad right; the middle
// mouse button is button 1 too.
#include <SDL2/SDL.h>

#include <array>
#include <memory>
#include <mutex>
#include <vector>

#include "core/angles.hpp"
#include "tracker/imu_fusion.hpp"
#include "task/input.hpp"
#include "view/view.hpp"

namespace pourlab::view {

/// Accumulated hand motion: offsets from the pose the vessel had when the input started,
/// plus the gamepad's current rates (integrated over simulation time by the input).
struct HandState {
  std::mutex mutex;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // cm
  double theta = 0, phi = 0;                          // radians, absolute tilt
  bool level_requested = false;
  // Gamepad rates, in [-1, 1] per axis (already dead-zoned).
  double move_x = 0, move_z = 0, lift = 0, tilt_theta = 0, tilt_phi = 0;
  bool gamepad_connected = false;
  // A task's controls (by their order among the analog ones / the buttons).
  std::array<double, 2> analog{};             // set by keys and ctrl/shift+wheel, 0..1, stays set
  std::array<double, 2> trigger{};            // the gamepad's right and left trigger, 0..1
  std::array<bool, 3> button_keys{};          // b, n, m (and the middle mouse button: 0)
  std::array<bool, 3> button_pad{};           // X, Y, d-pad right
  double shoulder_lift = 0;                   // right shoulder - left shoulder: -1, 0, 1
  // The pad's own attitude (gyro input): from its gyroscope and accelerometer, world frame.
  bool motion_sensors = false;                // the first pad has both sensors
  bool attitude_known = false;                // ... and they have spoken
  Eigen::Quaterniond pad_attitude = Eigen::Quaterniond::Identity();
};

/// How much one press of ] or [ (or a ctrl+wheel notch) turns an analog control; shift: 5x.
inline constexpr double kControlStep = 0.02;

/// Gains of the controls (cm per pixel, radians per pixel, ...).
struct HandGains {
  double cm_per_pixel = 0.05;
  double cm_per_wheel_notch = 0.5;
  double rad_per_pixel = 0.004;
  double rad_per_key = 2.0 * kDegree;
  double gamepad_cm_per_s = 20.0;
  double gamepad_rad_per_s = 1.0;
};

/// Applies one SDL event to the hand state and the controls (quit, restart, pause).
void handle_event(const SDL_Event& event, HandState& hand, const HandGains& gains,
                  Controls& controls);

/// Opens and closes game controllers as they come and go, and reads their sticks into the
/// hand state. Owns the SDL_GameController handles. A pad with a gyroscope and an
/// accelerometer (DualShock 4, DualSense, Switch Pro, Steam controller) has them switched on,
/// and its sensor events are fused into its attitude (tracker::ImuFusion); a click of the
/// left stick re-centres the heading.
class Gamepads {
 public:
  Gamepads() = default;
  ~Gamepads();
  Gamepads(const Gamepads&) = delete;
  Gamepads& operator=(const Gamepads&) = delete;
  void on_event(const SDL_Event& event);
  void read(HandState& hand);
  /// SDL_GameControllerRumble on every pad (strengths 0..1); true when one took it.
  bool rumble(double low, double high, int ms);

 private:
  std::vector<SDL_GameController*> pads_;
  tracker::ImuFusion fusion_;
  Eigen::Vector3d last_accel_ = Eigen::Vector3d::Zero();
  std::uint64_t last_gyro_us_ = 0;  // the last gyroscope reading's time (0: none yet)
  bool recentre_held_ = false;
};

std::unique_ptr<task::PoseInput> make_mouse_input(std::shared_ptr<HandState> hand);
std::unique_ptr<task::PoseInput> make_gamepad_input(std::shared_ptr<HandState> hand,
                                                    HandGains gains);
/// The gamepad held like a cup: its attitude turns the vessel, the sticks still move it.
std::unique_ptr<task::PoseInput> make_gyro_input(std::shared_ptr<HandState> hand, HandGains gains);

}  // namespace pourlab::view
