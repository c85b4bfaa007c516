// Window events and the mouse and gamepad inputs (window_input.hpp).
#include "view/window_input.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace pourlab::view {

void handle_event(const SDL_Event& e, HandState& hand, const HandGains& g, Controls& c) {
  std::lock_guard lock(hand.mutex);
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
      break;
    case SDL_MOUSEWHEEL:
      hand.offset.y() += g.cm_per_wheel_notch * e.wheel.y;
      break;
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
    if (auto* p = SDL_GameControllerOpen(e.cdevice.which)) pads_.push_back(p);
  } else if (e.type == SDL_CONTROLLERDEVICEREMOVED) {
    for (auto it = pads_.begin(); it != pads_.end(); ++it) {
      if (SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(*it)) == e.cdevice.which) {
        SDL_GameControllerClose(*it);
        pads_.erase(it);
        break;
      }
    }
  }
}

void Gamepads::read(HandState& hand) const {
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
}

namespace {

// Both inputs: the vessel's pose when the input first sampled, plus the hand's offsets.
class HandInput : public task::PoseInput {
 public:
  HandInput(std::shared_ptr<HandState> hand, bool gamepad, HandGains gains)
      : hand_(std::move(hand)), gamepad_(gamepad), gains_(gains) {}
  std::string name() const override { return gamepad_ ? "gamepad" : "mouse"; }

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
      if (!hand_->gamepad_connected) {
        s.valid = false;
        s.message = "no gamepad: plug one in (or use --input mouse)";
        last_t_ = t;
        s.pose = current;
        return s;
      }
      const double dt = std::clamp(t - last_t_, 0.0, 0.1);
      hand_->offset.x() += gains_.gamepad_cm_per_s * hand_->move_x * dt;
      hand_->offset.z() += gains_.gamepad_cm_per_s * hand_->move_z * dt;
      hand_->offset.y() += gains_.gamepad_cm_per_s * 0.5 * hand_->lift * dt;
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
    return s;
  }

 private:
  std::shared_ptr<HandState> hand_;
  bool gamepad_;
  HandGains gains_;
  std::optional<geometry::Pose> base_;
  double last_t_ = 0;
};

}  // namespace

std::unique_ptr<task::PoseInput> make_mouse_input(std::shared_ptr<HandState> hand) {
  return std::make_unique<HandInput>(std::move(hand), false, HandGains{});
}

std::unique_ptr<task::PoseInput> make_gamepad_input(std::shared_ptr<HandState> hand,
                                                    HandGains gains) {
  return std::make_unique<HandInput>(std::move(hand), true, gains);
}

}  // namespace pourlab::view
