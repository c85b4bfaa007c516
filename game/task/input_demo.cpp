#include "task/input_demo.hpp"

#include "task/task_script.hpp"

namespace pourlab::task {

InputSample DemoInput::sample(double t, const geometry::Pose&) {
  InputSample s;
  s.pose = script_.demo(t, &s.controls);
  return s;
}

}  // namespace pourlab::task
