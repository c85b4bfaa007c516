#pragma once
// The `still` input: the idle trainee. Every sample is the held vessel's current pose, so
// the vessel stays where the scene put it for the whole time limit (and a vessel the task
// hands over with scene:hold stays where it was). `pourlab check` plays it to make sure doing
// nothing does not score (scripts/README.md, "score"); `--input still` plays and records it
// like any other input.
#include "task/input.hpp"

namespace pourlab::task {

class StillInput : public PoseInput {
 public:
  std::string name() const override { return "still"; }
  InputSample sample(double /*t*/, const geometry::Pose& current) override { return {current, true, {}, {}}; }
};

}  // namespace pourlab::task
