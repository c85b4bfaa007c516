// The touch of a play (session_touch.hpp).
#include "app/session_touch.hpp"

namespace pourlab::app {

bool input_rumbles(const std::string& name) { return name == "gamepad" || name == "gyro"; }

void SessionTouch::start() {
  planner_ = TouchPlanner{};
  sent_ = false;
}

void SessionTouch::frame(const task::Session& s) {
  if (!enabled_ || s.input() == nullptr || !input_rumbles(s.input()->name())) return;
  if (const std::optional<Rumble> r = planner_.frame(touch_flow(s.world(), s.scene().held)))
    sent_ = send_(*r) || sent_;
}

std::optional<nlohmann::json> SessionTouch::stats_json() const {
  if (!sent_) return std::nullopt;
  return touch_json(planner_.stats());
}

}  // namespace pourlab::app
