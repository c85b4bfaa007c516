// The `pour` scene (see pour_scene.hpp): the reference pour of issue 8 as a world.
#include "scenes/pour_scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"

namespace pourlab::scenes {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double number(std::string_view key, std::string_view value) {
  double x = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), x);
  if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(x))
    throw InputError("pour scene: --set " + std::string(key) + "=" + std::string(value) +
                     ": not a finite number");
  return x;
}

void require(bool ok, std::string_view key, double x, const char* range) {
  if (!ok)
    throw InputError("pour scene: --set " + std::string(key) + "=" + std::to_string(x) + ": must be " + range);
}

std::shared_ptr<const geometry::Shape> shape_of(const std::string& spec) {
  try {
    return geometry::parse_shape(spec);
  } catch (const geometry::GeometryError& e) {
    throw InputError("pour scene: --set shape=" + spec + ": " + e.what());
  }
}

}  // namespace

void set_pour_option(PourSceneDef& def, std::string_view key, std::string_view value) {
  if (key == "shape") {
    def.shape = std::string(value);
    return;
  }
  if (key == "pour") {
    def.pour = liquid::parse_pour_model(std::string(value));
    return;
  }
  if (key != "fill" && key != "start" && key != "rate" && key != "to" && key != "until" && key != "cd")
    throw InputError("pour scene: unknown option '" + std::string(key) + "', expected one of: " +
                     std::string(kPourSceneKeys));
  const double x = number(key, value);
  if (key == "fill") {
    require(x >= 0, key, x, ">= 0 cc");
    def.fill_cc = x;
  } else if (key == "start") {
    require(x >= 0, key, x, ">= 0 s");
    def.start_s = x;
  } else if (key == "rate") {
    require(x > 0, key, x, "> 0 deg/s");
    def.rate_deg_s = x;
  } else if (key == "to") {
    require(x >= 0 && x <= 180, key, x, "in [0, 180] deg");
    def.to_deg = x;
  } else if (key == "until") {
    require(x > 0 && x <= 3600, key, x, "in (0, 3600] s");
    def.until_s = x;
  } else {
    require(x > 0 && x <= 2, key, x, "in (0, 2]");
    def.discharge_coefficient = x;
  }
}

PourScene::PourScene(const PourSceneDef& def) : def_(def) {
  liquid::VesselDef cup = liquid::default_vessel_def();
  cup.name = "cup";
  cup.shape = shape_of(def.shape);
  const double upright = cup.shape->capacity(geometry::Orientation{});
  if (def.fill_cc > upright)
    throw InputError("pour scene: --set fill=" + std::to_string(def.fill_cc) + ": more than " + cup.shape->describe() +
                     " holds upright (" + std::to_string(upright) + " cc)");
  // The pivot is the centre of the rim (the reference cup turns about it): the centroid of
  // the mouth polygon, in the vessel frame. Put it 30 cm up so the poured stream has room.
  rim_centre_ = geometry::Vec3::Zero();
  for (const auto& p : cup.shape->rim()) rim_centre_ += p;
  if (!cup.shape->rim().empty()) rim_centre_ /= static_cast<double>(cup.shape->rim().size());
  pivot_ = geometry::Vec3(0, 30, 0);
  cup.held = true;
  cup.contents_cc = {def.fill_cc};
  cup.pour = def.pour;
  cup.discharge_coefficient = def.discharge_coefficient;
  cup.pose = pose_at(0);
  cup_ = world_.add_vessel(cup);
}

double PourScene::tilt_deg(double t) const {
  return std::clamp((t - def_.start_s) * def_.rate_deg_s, 0.0, def_.to_deg);
}

geometry::Pose PourScene::pose_at(double t) const {
  geometry::Pose p;
  p.orientation.theta = tilt_deg(t) * kDeg;  // tips the mouth towards -x
  p.position = pivot_ - geometry::rotation(p.orientation) * rim_centre_;
  return p;
}

void PourScene::drive(double t) { world_.set_pose(cup_, pose_at(t)); }

}  // namespace pourlab::scenes
