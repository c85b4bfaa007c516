#pragma once
// Inputs: where the held vessel's pose comes from. One interface for every source -- demo
// (the task's demo(scene, t)), mouse and gamepad (the window), tracker:PORT (the serial
// driver), replay:FILE (a recorded pose stream) -- so the task runtime neither knows nor
// cares who is at the controls, and a recording captures any of them the same way.
#include <memory>
#include <string>

#include "geometry/geometry.hpp"

namespace pourlab::task {

struct InputSample {
  geometry::Pose pose;  // the held vessel's target pose (world frame, cm, radians)
  /// False while the source has nothing to say (tracker lost, gamepad unplugged): the game
  /// pauses the simulation and shows `message` instead of moving the vessel.
  bool valid = true;
  std::string message;
};

class PoseInput {
 public:
  virtual ~PoseInput() = default;
  /// "demo", "mouse", "gamepad", "tracker:/dev/ttyUSB0", "replay:run.replay".
  virtual std::string name() const = 0;
  /// The pose for simulation time t (s), given the held vessel's current pose. Called once
  /// per simulation step on the simulation thread; must never block (a device is read on
  /// its own thread and this returns the newest sample).
  virtual InputSample sample(double t, const geometry::Pose& current) = 0;
};

}  // namespace pourlab::task
