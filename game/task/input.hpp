#pragma once
// Inputs: where the held vessel's pose comes from. One interface for every source -- demo
// (the task's demo(scene, t)), mouse and gamepad (the window), tracker:PORT (the serial
// driver), replay:FILE (a recorded pose stream) -- so the task runtime neither knows nor
// cares who is at the controls, and a recording captures any of them the same way.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/geometry.hpp"

namespace pourlab::task {

/// A control the task declares besides the held vessel's pose (`controls = {valve =
/// "analog", drop = "button"}`, scripts/README.md "Controls"): an analog one reads 0..1, a
/// button 0 (up) or 1 (down).
struct ControlDecl {
  std::string name;
  bool button = false;
  bool operator==(const ControlDecl&) const = default;
};

struct InputSample {
  geometry::Pose pose;  // the held vessel's target pose (world frame, cm, radians)
  /// False while the source has nothing to say (tracker lost, gamepad unplugged): the game
  /// pauses the simulation and shows `message` instead of moving the vessel.
  bool valid = true;
  std::string message;
  /// The declared controls' values, in the order of declare_controls (analog 0..1, a button
  /// 0 or 1). A source that gives fewer leaves the rest at 0: not turned, not pressed.
  std::vector<double> controls;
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
  /// The task's controls, in the order sample() gives them; called once before the first
  /// sample. A source without controls ignores it.
  virtual void declare_controls(const std::vector<ControlDecl>& controls) { (void)controls; }
  /// scene:hold changed the held vessel, which stands at `pose`: a hand-driven source takes
  /// it as where the hand now is, so the vessel does not jump on the next sample. A source
  /// that gives absolute poses (demo, replay) ignores it.
  virtual void re_anchor(const geometry::Pose& pose) { (void)pose; }
  /// A step slot went by without a sample asked (no vessel held and no controls): the
  /// recorder still wrote one for it, so a recording's source steps past it and its n-th
  /// sample stays the n-th slot's. A live source ignores it.
  virtual void skip() {}
  /// Where the trainee's head is against where it sat at rest (centred in front of the
  /// screen at the viewing distance), cm in the screen's frame (x right, y up, z towards
  /// the viewer), from a tracker station on the head: the head-coupled view's (drawing
  /// only, never recorded). None: no head is tracked.
  virtual std::optional<Eigen::Vector3d> head_offset() const { return std::nullopt; }
};

}  // namespace pourlab::task
