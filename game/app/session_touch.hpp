#pragma once
// The touch of a play (issue 18, docs/rendering.md, "Touch"): after each frame the held
// vessel's flows go to the planner (touch_plan.hpp, pure), and what it decides goes through
// `send` -- in the game the Display's rumble, SDL_GameControllerRumble -- only while a
// gamepad (or the gamepad held like a cup, gyro) moves the vessel and --no-rumble is not
// given. What was sent is the session's "touch" in its result and replay. Nothing here
// touches the world.
#include <functional>
#include <optional>

#include <nlohmann/json.hpp>

#include "app/touch_plan.hpp"
#include "task/session.hpp"

namespace pourlab::app {

class SessionTouch {
 public:
  /// `send` returns whether a device took the command; `enabled` false (--no-rumble) sends
  /// nothing ever.
  SessionTouch(std::function<bool(const Rumble&)> send, bool enabled) : send_(std::move(send)), enabled_(enabled) {}

  /// A new session: the flows and the counts start again.
  void start();
  /// After each frame of play.
  void frame(const task::Session& session);
  /// What was sent this session, for the result (and so the replay); none when nothing was.
  std::optional<nlohmann::json> stats_json() const;

 private:
  std::function<bool(const Rumble&)> send_;
  bool enabled_;
  TouchPlanner planner_;
  bool sent_ = false;  // a device took at least one command this session
};

/// Whether an input rumbles: the gamepad, and the gamepad held like a cup.
bool input_rumbles(const std::string& input_name);

}  // namespace pourlab::app
