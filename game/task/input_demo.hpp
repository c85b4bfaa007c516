#pragma once
// The `demo` input: the held vessel's pose from the task's own demo(scene, t) -- a
// demonstration run that passes the task, and the default input when nobody is at the
// controls (pourlab check, tools/play without a display).
#include "task/input.hpp"

namespace pourlab::task {

class TaskScript;

class DemoInput : public PoseInput {
 public:
  explicit DemoInput(TaskScript& script) : script_(script) {}
  std::string name() const override { return "demo"; }
  /// Calls demo(scene, t); a bad pose or a script error throws ScriptError.
  InputSample sample(double t, const geometry::Pose& current) override;

 private:
  TaskScript& script_;
};

}  // namespace pourlab::task
