// The hemisphere: the driver tells the device which half-space the receiver works in, and
// follows the receiver across the boundary, where the device's reports flip sign.
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"
#include "tracker/fake_isotrak.hpp"
#include "tracker/tracker.hpp"

using namespace pourlab::tracker;
using namespace pourlab::tracker::testing;
using Eigen::Vector3d;

namespace {

// The true path: along x from +4 cm to -4 cm through the boundary plane x = 0 of the forward
// hemisphere, 10 cm to the right, in 0.25 cm steps, and back.
std::vector<Vector3d> crossing_path() {
  std::vector<Vector3d> path;
  for (int i = 0; i <= 32; ++i) path.emplace_back(4 - 0.25 * i, 10, -3);
  for (int i = 31; i >= 0; --i) path.push_back(path[static_cast<std::size_t>(i)]);
  return path;
}

// What the device reports for a true position: the point in the forward hemisphere.
Vector3d reported(const Vector3d& q) { return q.x() < 0 ? Vector3d(-q) : q; }

TEST(HemisphereUnfolder, FollowsTheReceiverAcrossTheBoundaryAndBack) {
  HemisphereUnfolder u(Vector3d::UnitX());
  for (const Vector3d& q : crossing_path()) {
    EXPECT_TRUE(u.unfold(reported(q)).isApprox(q, 1e-12)) << q.transpose();
  }
  EXPECT_FALSE(u.crossed());
}

TEST(HemisphereUnfolder, AFastMoveFarFromThePlaneIsNotAFlip) {
  HemisphereUnfolder u(Vector3d::UnitX());
  // 20 cm in front, then a jump to about the mirror point of the same distance: far from the
  // boundary a report cannot have crossed it, so this is a (strange) move, not a flip.
  EXPECT_TRUE(u.unfold({20, 1, 0}).isApprox(Vector3d(20, 1, 0)));
  EXPECT_TRUE(u.unfold({20, -1, 0}).isApprox(Vector3d(20, -1, 0)));
  EXPECT_FALSE(u.crossed());
  // With no hemisphere nothing is unfolded.
  HemisphereUnfolder off(Vector3d::Zero());
  EXPECT_TRUE(off.unfold({0.1, 10, -3}).isApprox(Vector3d(0.1, 10, -3)));
  EXPECT_TRUE(off.unfold({-0.1, -10, 3}).isApprox(Vector3d(-0.1, -10, 3)));
}

// End to end: the simulator mirrors reports into the hemisphere the driver sets (H1,1,0,0);
// the driver's records follow the true path through the boundary.
TEST(Driver, SetsTheHemisphereAndFollowsTheReceiverThroughIt) {
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("pourlab-crossing-" + std::to_string(::getpid()) + ".txt")).string();
  {
    std::ofstream out(file);
    for (const Vector3d& q : crossing_path()) out << q.x() << ' ' << q.y() << ' ' << q.z() << " 0 0 0\n";
  }
  FakeIsotrakConfig dc = fast_device();
  dc.motion_file = file;
  FakeIsotrak device(dc);
  Tracker tracker(fast_config(device.path()));
  std::vector<Sample> all;
  eventually([&] {
    tracker.take_all(all);
    return all.size() >= 200;
  });
  std::filesystem::remove(file);
  ASSERT_GE(all.size(), 200u) << tracker.status().message;
  EXPECT_NE(device.stats().received.find("H1,1,0,0\r"), std::string::npos);
  int behind = 0;
  for (const Sample& s : all) {
    const Vector3d p = s.record.position_cm();
    EXPECT_NEAR(p.y(), 10, 0.011) << "the flip must never reach the game: " << p.transpose();
    EXPECT_NEAR(p.z(), -3, 0.011);
    if (p.x() < -0.5) ++behind;
  }
  EXPECT_GT(behind, 20) << "the path's far side must come through as it is";
}

}  // namespace
