// Calibration: the decomposition into theta, phi, psi (with its singular poses), the
// mapping of positions and turns from the tracker's frame to the scene, calibrating from
// marks, and the JSON file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "core/errors.hpp"
#include "tracker/tracker.hpp"

using namespace pourlab::tracker;
using pourlab::geometry::Orientation;
using pourlab::geometry::rotation;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
constexpr double kPi = std::numbers::pi;
double deg(double d) { return d * kPi / 180; }

Eigen::Quaterniond turn(double angle, const Vector3d& axis) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)); }
}  // namespace

TEST(Decompose, RoundTripsRegularOrientations) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> any(-3.1, 3.1), tilt(-1.55, 1.55);
  for (int i = 0; i < 1000; ++i) {
    const Orientation o{any(rng), tilt(rng), any(rng)};
    const Orientation d = decompose(rotation(o), o);
    EXPECT_NEAR(d.theta, o.theta, 1e-9);
    EXPECT_NEAR(d.phi, o.phi, 1e-9);
    EXPECT_NEAR(d.psi, o.psi, 1e-9);
    // From a neutral previous the angles may differ by 2 pi but the rotation is the same.
    EXPECT_TRUE(rotation(decompose(rotation(o))).isApprox(rotation(o), 1e-12));
  }
}

TEST(Decompose, SingularPosesKeepThetaAndStillReproduceTheRotation) {
  for (double phi : {kPi / 2, -kPi / 2}) {
    const Orientation o{0.7, phi, 0.2};
    const Matrix3d R = rotation(o);
    for (double previous_theta : {0.7, 0.1, -2.0}) {
      const Orientation d = decompose(R, {previous_theta, 0, 0});
      EXPECT_DOUBLE_EQ(d.theta, previous_theta);
      EXPECT_NEAR(std::abs(d.phi), kPi / 2, 1e-12);
      EXPECT_TRUE(rotation(d).isApprox(R, 1e-12)) << previous_theta;
      EXPECT_TRUE(std::isfinite(d.psi));
    }
  }
}

TEST(Decompose, NearSingularPosesStayAccurate) {
  for (double eps : {1e-4, 1e-7, 1e-10, 1e-13}) {
    const Orientation o{0.4, kPi / 2 - eps, -0.3};
    const Orientation d = decompose(rotation(o), o);
    EXPECT_TRUE(rotation(d).isApprox(rotation(o), 1e-9)) << eps;
  }
}

TEST(Decompose, UnwrapsTowardsThePreviousAngles) {
  const Orientation o{0.1, 0.2, 0.3};
  const Orientation d = decompose(rotation(o), {2 * kPi, 0, -2 * kPi});
  EXPECT_NEAR(d.theta, 2 * kPi + 0.1, 1e-12);
  EXPECT_NEAR(d.psi, -2 * kPi + 0.3, 1e-12);
}

TEST(Calibration, LevelCupIsUprightAndTurnsFollowTheRealCup) {
  Calibration c;
  c.level = turn(0.8, Vector3d(1, 2, 3).normalized());  // any mounting of the receiver
  const Orientation level = decompose(c.vessel_rotation(c.level));
  EXPECT_NEAR(level.theta, 0, 1e-12);
  EXPECT_NEAR(level.phi, 0, 1e-12);
  EXPECT_NEAR(level.psi, 0, 1e-12);
  // Turning the cup about the source's z (down = scene -y) spins the vessel about its axis.
  Orientation spun = decompose(c.vessel_rotation(turn(deg(30), Vector3d::UnitZ()) * c.level));
  EXPECT_NEAR(spun.psi, deg(-30), 1e-12);
  EXPECT_NEAR(spun.phi, 0, 1e-12);
  // Tilting about the source's x (forward = scene -z) is theta, the pouring tilt.
  Orientation tilted = decompose(c.vessel_rotation(turn(deg(40), Vector3d::UnitX()) * c.level));
  EXPECT_NEAR(tilted.theta, deg(-40), 1e-12);
  EXPECT_NEAR(tilted.phi, 0, 1e-12);
  // ... about the source's y (right = scene +x) is phi.
  Orientation pitched = decompose(c.vessel_rotation(turn(deg(25), Vector3d::UnitY()) * c.level));
  EXPECT_NEAR(pitched.phi, deg(25), 1e-12);
  EXPECT_NEAR(pitched.theta, 0, 1e-12);
}

TEST(Calibration, TheMountingDropsOut) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Quaterniond delta = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    Calibration a, b;
    a.level = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    b.level = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    EXPECT_TRUE(a.vessel_rotation(delta * a.level).isApprox(b.vessel_rotation(delta * b.level), 1e-12));
  }
}

TEST(Calibration, PositionsGoToTheScene) {
  Calibration c;
  EXPECT_TRUE(c.scene_position(c.tracker_origin).isApprox(c.scene_origin));
  c.gain = 2;
  const Vector3d down = c.scene_position(c.tracker_origin + Vector3d(0, 0, 1)) - c.scene_origin;
  EXPECT_TRUE(down.isApprox(Vector3d(0, -2, 0)));  // tracker z is down
  const Vector3d right = c.scene_position(c.tracker_origin + Vector3d(0, 1, 0)) - c.scene_origin;
  EXPECT_TRUE(right.isApprox(Vector3d(2, 0, 0)));
  const Vector3d away = c.scene_position(c.tracker_origin + Vector3d(1, 0, 0)) - c.scene_origin;
  EXPECT_TRUE(away.isApprox(Vector3d(0, 0, -2)));
}

TEST(Calibration, VesselPoseOfARecord) {
  Calibration c;
  Record r;
  r.position = {25, 1, -2};
  const Eigen::Quaterniond q = turn(deg(40), Vector3d::UnitX());
  r.quaternion = {q.w(), q.x(), q.y(), q.z()};
  const auto pose = c.vessel_pose(r);
  EXPECT_TRUE(pose.position.isApprox(Vector3d(1, 14, 0)));
  EXPECT_NEAR(pose.orientation.theta, deg(-40), 1e-12);
}

TEST(Calibrate, FromMarks) {
  const Matrix3d axes = Calibration{}.axes;
  CalibrationMarks m;
  m.level = turn(0.3, Vector3d::UnitX());
  m.mark_a = {25, -10, 0};  // tracker y is the scene's x: the marks lie along it
  m.mark_b = {25, 10, 0};
  m.scene_a = {-20, 12, 0};
  m.scene_b = {20, 12, 0};
  Calibration c = calibrate(m, axes);
  EXPECT_NEAR(c.yaw, 0, 1e-12);
  EXPECT_NEAR(c.gain, 2, 1e-12);  // 40 cm in the scene for 20 cm on the table
  EXPECT_TRUE(c.scene_position(m.mark_a).isApprox(m.scene_a));
  EXPECT_TRUE(c.scene_position(m.mark_b).isApprox(m.scene_b));
  EXPECT_TRUE(c.vessel_rotation(m.level).isApprox(Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(calibrate(m, axes, 1.5).gain, 1.5, 0);

  // The source sits turned by 30 degrees about its vertical: the yaw takes it out.
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(deg(30), Vector3d::UnitZ()).toRotationMatrix();
  CalibrationMarks t = m;
  t.mark_a = turned * m.mark_a;
  t.mark_b = turned * m.mark_b;
  c = calibrate(t, axes);
  EXPECT_TRUE(c.scene_position(t.mark_b).isApprox(t.scene_b, 1e-12));
  EXPECT_NEAR(std::abs(c.yaw), deg(30), 1e-12);
}

// A receiver 6 cm above the cup's centre (on the handle's top, say): the cup turns about
// its own centre, not about the receiver, and calibrating from marks puts the centre on them.
TEST(Calibration, TheLeverArmTurnsTheCupAboutItsOwnCentre) {
  Calibration c;
  c.receiver_offset = {0, -6, 0};  // from the receiver down to C, in the vessel's frame
  Record r;
  r.position = {25, 0, 0};  // the calibration's origin: scene (0, 12, 0)
  r.quaternion = {1, 0, 0, 0};
  EXPECT_TRUE(c.vessel_pose(r).position.isApprox(Vector3d(0, 6, 0), 1e-12));
  // Rolled 90 degrees about the tracker's forward axis (the scene's -z): the vessel's up
  // axis points along scene -x... and C, 6 cm down that axis from the receiver, lies at +x.
  const Eigen::Quaterniond q = turn(deg(90), Vector3d::UnitX());
  r.quaternion = {q.w(), q.x(), q.y(), q.z()};
  const auto pose = c.vessel_pose(r);
  const Vector3d up = rotation(pose.orientation) * Vector3d::UnitY();
  EXPECT_TRUE((pose.position - Vector3d(0, 12, 0)).isApprox(-6 * up, 1e-12)) << pose.position.transpose();
  EXPECT_NEAR(std::abs(up.x()), 1, 1e-12);

  CalibrationMarks m;
  m.mark_a = {25, -10, 0};
  m.mark_b = {25, 10, 0};
  m.receiver_offset = {1, -6, 2};
  const Calibration k = calibrate(m, Calibration{}.axes);
  Record on_a;
  on_a.position = {m.mark_a.x(), m.mark_a.y(), m.mark_a.z()};
  on_a.quaternion = {1, 0, 0, 0};
  EXPECT_TRUE(k.vessel_pose(on_a).position.isApprox(m.scene_a, 1e-12));
  EXPECT_TRUE(calibration_from_json(to_json(k), "mem").receiver_offset.isApprox(m.receiver_offset));
}

TEST(Calibrate, RefusesMarksThatSayNothing) {
  CalibrationMarks m;
  m.level = Eigen::Quaterniond::Identity();
  m.mark_a = {25, 0, 0};
  m.mark_b = {25, 0.5, 0};
  EXPECT_THROW(calibrate(m, Calibration{}.axes), pourlab::InputError);
  m.mark_b = {25, 0, -20};  // straight above
  EXPECT_THROW(calibrate(m, Calibration{}.axes), pourlab::InputError);
}

TEST(CalibrationFile, RoundTripsAndTheDefaultIsTheBuiltIn) {
  Calibration c;
  c.yaw = 0.25;
  c.gain = 1.7;
  c.level = turn(0.4, Vector3d(0, 1, 1).normalized());
  const Calibration back = calibration_from_json(to_json(c), "mem");
  EXPECT_TRUE(back.axes.isApprox(c.axes));
  EXPECT_NEAR(back.yaw, c.yaw, 1e-12);
  EXPECT_DOUBLE_EQ(back.gain, c.gain);
  EXPECT_TRUE(back.level.isApprox(c.level, 1e-12));

  const Calibration d = load_calibration(std::string(POURLAB_SOURCE_ROOT) + "/assets/calibration/default.json");
  const Calibration builtin;
  EXPECT_TRUE(d.axes.isApprox(builtin.axes));
  EXPECT_TRUE(d.tracker_origin.isApprox(builtin.tracker_origin));
  EXPECT_TRUE(d.scene_origin.isApprox(builtin.scene_origin));
  EXPECT_TRUE(d.receiver_offset.isZero()) << "a file without receiver_offset_cm means zero";
  EXPECT_EQ(d.gain, builtin.gain);
  EXPECT_EQ(d.yaw, builtin.yaw);

  const auto path = std::filesystem::temp_directory_path() / ("pourlab-cal-" + std::to_string(::getpid()) + ".json");
  save_calibration(c, path.string());
  EXPECT_DOUBLE_EQ(load_calibration(path.string()).gain, 1.7);
  std::filesystem::remove(path);
}

namespace {

// What calibration_from_json says of `text` read as "cal.json" ("no error" when it takes it).
std::string message(const std::string& text) {
  try {
    calibration_from_json(text, "cal.json");
  } catch (const pourlab::InputError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

}  // namespace

TEST(CalibrationFile, BadFilesNameTheProblem) {
  const std::string good = to_json(Calibration{});
  EXPECT_NE(message("{").find("cal.json: not valid JSON"), std::string::npos);
  EXPECT_NE(message("[]").find("not a calibration file"), std::string::npos);
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_NE(message(edit("\"gain\": 1.0", "\"gain\": -1.0")).find("'gain'"), std::string::npos);
  EXPECT_NE(message(edit("\"gain\": 1.0", "\"gain\": \"big\"")).find("'gain' must be a number"), std::string::npos);
  EXPECT_NE(message(edit("\"gain\": 1.0,", "")).find("missing 'gain'"), std::string::npos);
  EXPECT_NE(message(edit("\"version\": 1", "\"version\": 9")).find("version"), std::string::npos);
  EXPECT_NE(message(edit("-1.0", "-2.0")).find("'axes' must be a rotation"), std::string::npos);
  EXPECT_NE(message(edit("\"level_quaternion\": [\n    1.0", "\"level_quaternion\": [\n    3.0")).find("unit quaternion"),
            std::string::npos);
  EXPECT_THROW(load_calibration("/nonexistent/cal.json"), pourlab::InputError);
  // Valid JSON that nlohmann refuses with out_of_range, not parse_error: was "internal error", exit 1.
  EXPECT_EQ(message(edit("\"gain\": 1.0", "\"gain\": 1e999")), "cal.json: holds a number too large for a double (over 1.8e308)");
  EXPECT_EQ(message(edit("\"gain\": 1.0", "\"viewing_distance_cm\": 1e9999, \"gain\": 1.0")),
            "cal.json: holds a number too large for a double (over 1.8e308)");
}

TEST(CalibrationFile, KeepsTheScreenAndViewingDistanceAndRefusesABadScreen) {
  // Saved with the calibration for stereo (docs/rendering.md, "Stereo"); a file without
  // them (every file from before) means the defaults.
  Calibration c;
  c.screen_width_cm = 60.2;
  c.screen_height_cm = 33.9;
  c.viewing_distance_cm = 75;
  c.head_rest = Vector3d(-30, 2, -40);
  const Calibration back = calibration_from_json(to_json(c), "mem");
  EXPECT_DOUBLE_EQ(back.screen_width_cm, 60.2);
  EXPECT_DOUBLE_EQ(back.screen_height_cm, 33.9);
  EXPECT_DOUBLE_EQ(back.viewing_distance_cm, 75);
  ASSERT_TRUE(back.head_rest.has_value());
  EXPECT_TRUE(back.head_rest->isApprox(*c.head_rest));
  const Calibration d = load_calibration(std::string(POURLAB_SOURCE_ROOT) + "/assets/calibration/default.json");
  EXPECT_DOUBLE_EQ(d.screen_width_cm, Calibration{}.screen_width_cm);
  EXPECT_DOUBLE_EQ(d.viewing_distance_cm, 60);
  EXPECT_FALSE(d.head_rest.has_value());

  const std::string good = to_json(Calibration{});
  auto with = [&](const std::string& key, const std::string& value) {
    nlohmann::json j = nlohmann::json::parse(good);
    j[key] = nlohmann::json::parse(value);
    return j.dump();
  };
  EXPECT_EQ(message(with("screen_size_cm", "[-3, 20]")),
            "cal.json: 'screen_size_cm' must be [width, height] of the picture as shown, each 5..1000 cm");
  EXPECT_NE(message(with("screen_size_cm", "[53]")).find("cal.json: 'screen_size_cm' must be an array of 2 numbers"),
            std::string::npos);
  EXPECT_NE(message(with("screen_size_cm", "\"big\"")).find("'screen_size_cm'"), std::string::npos);
  EXPECT_NE(message(with("viewing_distance_cm", "0")).find("cal.json: 'viewing_distance_cm' must be"), std::string::npos);
  // A rest at 1e300 put the head's offset there, and the eyes' frustum became NaN.
  EXPECT_EQ(message(with("head_rest_cm", "[1e300, 0, 0]")),
            "cal.json: 'head_rest_cm' must be 3 finite numbers, each within 100 m (10000 cm)");
  EXPECT_EQ(message(with("head_rest_cm", "[0, -10001, 0]")),
            "cal.json: 'head_rest_cm' must be 3 finite numbers, each within 100 m (10000 cm)");
  EXPECT_EQ(message(with("head_rest_cm", "[-30, 2, -10000]")), "no error");
}
