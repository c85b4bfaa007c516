#pragma once
// The `pour` scene of `pourlab sim` (issue 8): one held vessel pivoting about the centre of
// its rim, upright until `start`, then tilted at `rate` deg/s about world z up to `to` deg
// and held there until `until` s -- the schedule of ../shared/reference/pour_sph_A.csv, so
// its trace can be compared with a full fluid solver's (docs/pour-realism.md).
//
// Options (`--set KEY=VALUE`): shape (cylinder:r=4,h=10), fill (300 cc), start (0.5 s),
// rate (30 deg/s), to (90 deg), until (5.5 s), pour (weir | instant), cd (the weir's
// discharge coefficient, liquid::kLipDischargeCoefficient).
#include <string>
#include <string_view>

#include "liquid/lip_flow.hpp"
#include "liquid/liquid.hpp"

namespace pourlab::scenes {

struct PourSceneDef {
  std::string shape = "cylinder:r=4,h=10";
  double fill_cc = 300;      // in [0, upright capacity]
  double start_s = 0.5;      // >= 0
  double rate_deg_s = 30;    // > 0
  double to_deg = 90;        // in [0, 180]
  double until_s = 5.5;      // > 0: the scene's length
  liquid::PourModel pour = liquid::PourModel::weir;
  double discharge_coefficient = liquid::kLipDischargeCoefficient;  // > 0
};

/// The option keys, for --help and error messages.
inline constexpr std::string_view kPourSceneKeys = "shape, fill, start, rate, to, until, pour, cd";

/// Applies one `--set KEY=VALUE`. Throws InputError naming the key and the valid range.
void set_pour_option(PourSceneDef& def, std::string_view key, std::string_view value);

class PourScene {
 public:
  /// Builds the world; throws InputError for a bad shape or a fill the vessel cannot hold.
  explicit PourScene(const PourSceneDef& def);

  /// The held vessel's tilt (degrees) at time t of the schedule.
  double tilt_deg(double t) const;
  /// Its pose at time t: rotated by tilt_deg(t) about world z, the rim centre kept fixed.
  geometry::Pose pose_at(double t) const;
  /// Sets the held vessel's pose for the end of the frame that ends at time t.
  void drive(double t);
  double duration() const { return def_.until_s; }

  liquid::World& world() { return world_; }
  const liquid::World& world() const { return world_; }
  liquid::VesselId cup() const { return cup_; }

 private:
  PourSceneDef def_;
  geometry::Vec3 rim_centre_;   // vessel frame
  geometry::Vec3 pivot_;        // world: where the rim centre stays
  liquid::World world_;
  liquid::VesselId cup_;
};

}  // namespace pourlab::scenes
