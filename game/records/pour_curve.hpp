#pragma once
// The pour curve of an attempt (docs/records.md, "Pour curve"): every 1/10 s of simulated
// time, each vessel's volume per liquid kind, the held vessel's tilt, and the liquid spilled
// so far (so the report can show where the spill happened); with the task's marks at the end.
// Sampled from the world as the session runs; values rounded to 0.001 cc / 0.01 degree, which
// keeps a minute's curve to a few tens of kB of JSON.
#include <nlohmann/json.hpp>

#include <vector>

#include "liquid/liquid.hpp"
#include "script/wrap_scene.hpp"

namespace pourlab::records {

inline constexpr double kCurveHz = 10.0;

class PourCurveSampler {
 public:
  /// Call with the scene as each step begins (and once more at the end): a sample is kept
  /// whenever simulated time has entered a new 1/kCurveHz interval since the last kept one.
  void observe(const script::SceneBinding& scene);
  /// Keeps a sample of the scene now (the end of the attempt), unless one is at this time.
  void finish(const script::SceneBinding& scene);
  /// {"hz", "t", "tilt_deg", "spilled_cc", "held", "kinds", "vessels": {name: {kind: [...]}},
  ///  "marks": [{"vessel", "volume_cc", "label"}]}
  nlohmann::json json(const script::SceneBinding& scene) const;

 private:
  void keep(const script::SceneBinding& scene);
  long last_slot_ = -1;
  std::vector<double> t_, tilt_, spilled_;
  std::vector<std::vector<std::vector<double>>> volume_;  // [vessel][kind][sample]
};

}  // namespace pourlab::records
