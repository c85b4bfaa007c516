// Window events and the mouse and gamepad inputs (window_input.hpp).
#include "view/window_input.hpp"

#include "tracker/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace pourlab::view {

namespace {

// A task control's key: ] [ ' ; turn the analog ones, b n m hold the buttons.
void control_key(HandState& hand, SDL_Keycode key, Uint16 mod, bool down) {
  const double step = (mod & KMOD_SHIFT) ? 5 * kControlStep : kControlStep;
  auto turn = [&](std::size_t i, double by) { hand.analog[i] = std::clamp(hand.analog[i] + by, 0.0, 1.0); };
  switch (key) {
    case SDLK_RIGHTBRACKET: if (down) turn(0, step); break;
    case SDLK_LEFTBRACKET: if (down) turn(0, -step); break;
    case SDLK_QUOTE: if (down) turn(1, step); break;
    case SDLK_SEMICOLON: if (down) turn(1, -step); break;
    case SDLK_b: hand.button_keys[0] = down; break;
    case SDLK_n: hand.button_keys[1] = down; break;
    case SDLK_m: hand.button_keys[2] = down; break;
    default: break;
  }
}

}  // namespace

void handle_event(const SDL_Event& e, HandState& hand, const HandGains& g, Controls& c) {
  std::lock_guard lock(hand.mutex);
  if (e.type == SDL_KEYDOWN || e.type == SDL_KEYUP)
    control_key(hand, e.key.keysym.sym, e.key.keysym.mod, e.type == SDL_KEYDOWN);
  switch (e.type) {
    case SDL_QUIT:
      c.quit = true;
      break;
    case SDL_WINDOWEVENT:
      if (e.window.event == SDL_WINDOWEVENT_CLOSE) c.quit = true;
      break;
    case SDL_KEYDOWN:
      switch (e.key.keysym.sym) {
        case SDLK_ESCAPE: if (!e.key.repeat) c.back = true; break;
        case SDLK_r: if (!e.key.repeat) c.restart = true; break;
        case SDLK_c: if (!e.key.repeat) c.calibrate = true; break;
        case SDLK_TAB: if (!e.key.repeat) c.use_mouse = true; break;
        case SDLK_RETURN:
        case SDLK_KP_ENTER: if (!e.key.repeat) c.select = true; break;
        case SDLK_SPACE: if (!e.key.repeat) c.pause_toggled = !c.pause_toggled; break;
        case SDLK_LEFT: hand.theta += g.rad_per_key; break;
        case SDLK_RIGHT: hand.theta -= g.rad_per_key; break;
        // Up and down tilt the held vessel in play and move the choice in a menu; whoever
        // reads the controls takes the meaning of its screen.
        case SDLK_UP: hand.phi -= g.rad_per_key; c.up = true; break;
        case SDLK_DOWN: hand.phi += g.rad_per_key; c.down = true; break;
        case SDLK_PAGEUP: hand.offset.y() += g.cm_per_wheel_notch; break;
        case SDLK_PAGEDOWN: hand.offset.y() -= g.cm_per_wheel_notch; break;
        case SDLK_l: hand.level_requested = true; break;
        // ? is shift-slash on most layouts; F1 for a keyboard where it is not.
        case SDLK_SLASH:
        case SDLK_QUESTION:
        case SDLK_F1: if (!e.key.repeat) c.help_toggled = !c.help_toggled; break;
        case SDLK_F3: if (!e.key.repeat) c.debug_toggled = !c.debug_toggled; break;
        case SDLK_F2:
        case SDLK_BACKQUOTE: if (!e.key.repeat) c.console_toggled = !c.console_toggled; break;
        case SDLK_BACKSPACE: ++c.erase; break;
        default: break;
      }
      break;
    case SDL_MOUSEMOTION:
      if (e.motion.state & SDL_BUTTON_LMASK) {
        hand.offset.x() += g.cm_per_pixel * e.motion.xrel;
        hand.offset.z() += g.cm_per_pixel * e.motion.yrel;
      }
      if (e.motion.state & SDL_BUTTON_RMASK) {
        // Dragging right tips the vessel to the right (theta about z is counter-clockwise
        // seen from +z, the viewer): negative theta. Dragging down tips it towards the viewer.
        hand.theta -= g.rad_per_pixel * e.motion.xrel;
        hand.phi += g.rad_per_pixel * e.motion.yrel;
      }
      break;
    case SDL_TEXTINPUT:  // typed characters, composed by the keyboard layout (any Unicode)
      c.text += e.text.text;
      break;
    case SDL_MOUSEBUTTONDOWN:
      if (e.button.button == SDL_BUTTON_LEFT) c.click = true;
      if (e.button.button == SDL_BUTTON_MIDDLE) hand.button_keys[0] = true;
      break;
    case SDL_MOUSEBUTTONUP:
      if (e.button.button == SDL_BUTTON_MIDDLE) hand.button_keys[0] = false;
      break;
    case SDL_MOUSEWHEEL: {
      // ctrl+wheel turns analog control 1, shift+wheel control 2; the plain wheel lifts.
      const SDL_Keymod mod = SDL_GetModState();
      if (mod & (KMOD_CTRL | KMOD_SHIFT)) {
        const std::size_t i = (mod & KMOD_CTRL) ? 0 : 1;
        hand.analog[i] = std::clamp(hand.analog[i] + kControlStep * e.wheel.y, 0.0, 1.0);
      } else {
        hand.offset.y() += g.cm_per_wheel_notch * e.wheel.y;
      }
      break;
    }
    case SDL_CONTROLLERBUTTONDOWN:
      if (e.cbutton.button == SDL_CONTROLLER_BUTTON_A) {
        hand.level_requested = true;
        c.select = true;
      }
      if (e.cbutton.button == SDL_CONTROLLER_BUTTON_B) c.back = true;
      if (e.cbutton.button == SDL_CONTROLLER_BUTTON_START) c.pause_toggled = !c.pause_toggled;
      if (e.cbutton.button == SDL_CONTROLLER_BUTTON_BACK) c.restart = true;
      if (e.cbutton.button == SDL_CONTROLLER_BUTTON_DPAD_UP) c.up = true;
      if (e.cbutton.button == SDL_CONTROLLER_BUTTON_DPAD_DOWN) c.down = true;
      break;
    default:
      break;
  }
  // Keep tilts in a range a hand can reach (a full turn would only confuse the bubble).
  hand.theta = std::clamp(hand.theta, -3.0, 3.0);
  hand.phi = std::clamp(hand.phi, -3.0, 3.0);
}

Gamepads::~Gamepads() {
  for (auto* p : pads_) SDL_GameControllerClose(p);
}

void Gamepads::on_event(const SDL_Event& e) {
  if (e.type == SDL_CONTROLLERDEVICEADDED) {
    if (auto* p = SDL_GameControllerOpen(e.cdevice.which)) {
      pads_.push_back(p);
      for (SDL_SensorType t : {SDL_SENSOR_GYRO, SDL_SENSOR_ACCEL})
        if (SDL_GameControllerHasSensor(p, t)) SDL_GameControllerSetSensorEnabled(p, t, SDL_TRUE);
    }
  } else if (e.type == SDL_CONTROLLERSENSORUPDATE && !pads_.empty() &&
             SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(pads_.front())) == e.csensor.which) {
    const Eigen::Vector3d v(e.csensor.data[0], e.csensor.data[1], e.csensor.data[2]);
    if (e.csensor.sensor == SDL_SENSOR_ACCEL) {
      last_accel_ = v;
    } else if (e.csensor.sensor == SDL_SENSOR_GYRO) {
      // The hardware's microseconds where it gives them, else SDL's milliseconds.
      const std::uint64_t us = e.csensor.timestamp_us != 0 ? e.csensor.timestamp_us : std::uint64_t{e.csensor.timestamp} * 1000;
      if (last_gyro_us_ != 0 && us > last_gyro_us_) fusion_.update(static_cast<double>(us - last_gyro_us_) * 1e-6, v, last_accel_);
      else if (last_gyro_us_ == 0) fusion_.update(0.004, Eigen::Vector3d::Zero(), last_accel_);  // the first: tilt from gravity
      last_gyro_us_ = us;
    }
  } else if (e.type == SDL_CONTROLLERDEVICEREMOVED) {
    fusion_ = tracker::ImuFusion{};
    last_gyro_us_ = 0;
    for (auto it = pads_.begin(); it != pads_.end(); ++it) {
      if (SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(*it)) == e.cdevice.which) {
        SDL_GameControllerClose(*it);
        pads_.erase(it);
        break;
      }
    }
  }
}

bool Gamepads::rumble(double low, double high, int ms) {
  const auto level = [](double v) { return static_cast<Uint16>(std::clamp(v, 0.0, 1.0) * 65535.0 + 0.5); };
  bool taken = false;
  for (auto* p : pads_)
    taken = SDL_GameControllerRumble(p, level(low), level(high), static_cast<Uint32>(std::max(0, ms))) == 0 || taken;
  return taken;
}

void Gamepads::read(HandState& hand) {
  // A stick at rest reads a few hundred counts off zero; ignore the inner 15 %.
  auto axis = [](SDL_GameController* p, SDL_GameControllerAxis a) {
    const double v = SDL_GameControllerGetAxis(p, a) / 32767.0;
    return std::abs(v) < 0.15 ? 0.0 : std::clamp((v - std::copysign(0.15, v)) / 0.85, -1.0, 1.0);
  };
  std::lock_guard lock(hand.mutex);
  hand.gamepad_connected = !pads_.empty();
  hand.move_x = hand.move_z = hand.lift = hand.tilt_theta = hand.tilt_phi = 0;
  if (pads_.empty()) return;
  SDL_GameController* p = pads_.front();
  hand.move_x = axis(p, SDL_CONTROLLER_AXIS_LEFTX);
  hand.move_z = axis(p, SDL_CONTROLLER_AXIS_LEFTY);
  hand.tilt_theta = -axis(p, SDL_CONTROLLER_AXIS_RIGHTX);
  hand.tilt_phi = axis(p, SDL_CONTROLLER_AXIS_RIGHTY);
  hand.lift = axis(p, SDL_CONTROLLER_AXIS_TRIGGERRIGHT) - axis(p, SDL_CONTROLLER_AXIS_TRIGGERLEFT);
  hand.trigger = {std::max(0.0, axis(p, SDL_CONTROLLER_AXIS_TRIGGERRIGHT)),
                  std::max(0.0, axis(p, SDL_CONTROLLER_AXIS_TRIGGERLEFT))};
  auto held = [&](SDL_GameControllerButton b) { return SDL_GameControllerGetButton(p, b) != 0; };
  hand.button_pad = {held(SDL_CONTROLLER_BUTTON_X), held(SDL_CONTROLLER_BUTTON_Y),
                     held(SDL_CONTROLLER_BUTTON_DPAD_RIGHT)};
  hand.shoulder_lift = (held(SDL_CONTROLLER_BUTTON_RIGHTSHOULDER) ? 1.0 : 0.0) -
                       (held(SDL_CONTROLLER_BUTTON_LEFTSHOULDER) ? 1.0 : 0.0);
  hand.motion_sensors = SDL_GameControllerHasSensor(p, SDL_SENSOR_GYRO) && SDL_GameControllerHasSensor(p, SDL_SENSOR_ACCEL);
  const bool recentre = held(SDL_CONTROLLER_BUTTON_LEFTSTICK);
  if (recentre && !recentre_held_) fusion_.recentre();
  recentre_held_ = recentre;
  hand.attitude_known = fusion_.started();
  hand.pad_attitude = fusion_.attitude();
}

namespace {

// Both inputs: the vessel's pose when the input first sampled, plus the hand's offsets.
class HandInput : public task::PoseInput {
 public:
  HandInput(std::shared_ptr<HandState> hand, bool gamepad, HandGains gains, bool gyro = false)
      : hand_(std::move(hand)), gamepad_(gamepad || gyro), gyro_(gyro), gains_(gains) {}
  std::string name() const override { return gyro_ ? "gyro" : gamepad_ ? "gamepad" : "mouse"; }
  void declare_controls(const std::vector<task::ControlDecl>& controls) override { controls_ = controls; }
  // The next sample anchors on the newly held vessel where it stands, as the first did.
  void re_anchor(const geometry::Pose&) override { base_.reset(); }

  task::InputSample sample(double t, const geometry::Pose& current) override {
    std::lock_guard lock(hand_->mutex);
    if (!base_) {
      base_ = current;
      hand_->offset.setZero();
      hand_->theta = current.orientation.theta;
      hand_->phi = current.orientation.phi;
      last_t_ = t;
    }
    task::InputSample s;
    if (gamepad_) {
      const char* missing = !hand_->gamepad_connected ? "no gamepad: plug one in (or use --input mouse)"
                            : gyro_ && !hand_->motion_sensors
                                ? "this gamepad has no gyroscope and accelerometer (DualShock 4, DualSense, Switch Pro and "
                                  "Steam controllers have them): use --input gamepad"
                            : gyro_ && !hand_->attitude_known ? "waiting for the gamepad's motion sensors"
                                                              : nullptr;
      if (missing != nullptr) {
        s.valid = false;
        s.message = missing;
        last_t_ = t;
        s.pose = current;
        return s;
      }
      const double dt = std::clamp(t - last_t_, 0.0, 0.1);
      hand_->offset.x() += gains_.gamepad_cm_per_s * hand_->move_x * dt;
      hand_->offset.z() += gains_.gamepad_cm_per_s * hand_->move_z * dt;
      // With analog controls the triggers turn them; the shoulders lift instead.
      const double lift = analog_count() > 0 ? hand_->shoulder_lift : hand_->lift;
      hand_->offset.y() += gains_.gamepad_cm_per_s * 0.5 * lift * dt;
      hand_->theta = std::clamp(hand_->theta + gains_.gamepad_rad_per_s * hand_->tilt_theta * dt, -3.0, 3.0);
      hand_->phi = std::clamp(hand_->phi + gains_.gamepad_rad_per_s * hand_->tilt_phi * dt, -3.0, 3.0);
    }
    last_t_ = t;
    if (hand_->level_requested) {
      hand_->theta = hand_->phi = 0;
      hand_->level_requested = false;
    }
    s.pose.position = base_->position + hand_->offset;
    s.pose.orientation = {hand_->theta, hand_->phi, base_->orientation.psi};
    if (gyro_) {
      // The pad is the cup: its attitude (pad frame = the vessel's, y up) is the vessel's.
      s.pose.orientation = tracker::decompose(hand_->pad_attitude.toRotationMatrix(), previous_);
      previous_ = s.pose.orientation;
    }
    s.controls = control_values();
    return s;
  }

 private:
  std::shared_ptr<HandState> hand_;
  bool gamepad_;
  bool gyro_ = false;
  HandGains gains_;
  geometry::Orientation previous_;  // keeps the gyro's angles continuous
  std::optional<geometry::Pose> base_;
  double last_t_ = 0;
  std::vector<task::ControlDecl> controls_;

  std::size_t analog_count() const {
    return static_cast<std::size_t>(std::count_if(controls_.begin(), controls_.end(), [](const auto& c) { return !c.button; }));
  }
  // The declared controls from the hand state (its lock held): the n-th analog control from
  // its keys or its trigger, whichever is further open; the n-th button from its key or pad.
  std::vector<double> control_values() const {
    std::vector<double> out;
    std::size_t analog = 0, button = 0;
    for (const auto& c : controls_) {
      if (c.button) {
        const bool down = button < 3 && (hand_->button_keys[button] || (gamepad_ && hand_->button_pad[button]));
        out.push_back(down ? 1.0 : 0.0);
        ++button;
      } else {
        out.push_back(analog < 2 ? std::max(hand_->analog[analog], hand_->trigger[analog]) : 0.0);
        ++analog;
      }
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<task::PoseInput> make_mouse_input(std::shared_ptr<HandState> hand) {
  return std::make_unique<HandInput>(std::move(hand), false, HandGains{});
}

std::unique_ptr<task::PoseInput> make_gamepad_input(std::shared_ptr<HandState> hand,
                                                    HandGains gains) {
  return std::make_unique<HandInput>(std::move(hand), true, gains);
}

std::unique_ptr<task::PoseInput> make_gyro_input(std::shared_ptr<HandState> hand, HandGains gains) {
  return std::make_unique<HandInput>(std::move(hand), true, gains, true);
}

}  // namespace pourlab::view
