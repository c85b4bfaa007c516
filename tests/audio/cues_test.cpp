// The cues read from a liquid world: the air column and mouth of a vessel as it stands, the
// catch and landing rates, and that reading them changes nothing of the world.
#include <gtest/gtest.h>

#include <cmath>

#include "audio/audio.hpp"
#include "core/angles.hpp"

namespace pourlab::audio {
namespace {

liquid::World cylinder_under_tap(double tap_x, bool floor) {
  liquid::WorldDef def = liquid::default_world_def();
  def.has_floor = floor;
  def.floor_height = -8;
  liquid::World w(def);
  liquid::VesselDef v = liquid::default_vessel_def();
  v.name = "cup";
  v.shape = geometry::parse_shape("cylinder:r=3,h=12");
  w.add_vessel(v);
  liquid::TapDef t = liquid::default_tap_def();
  t.position = {tap_x, 20, 0};
  t.rate_cc_s = 20;
  t.radius = 0.4;
  w.add_tap(t);
  return w;
}

TEST(Cues, AirColumnOfAnUprightCylinderIsRimMinusLevel) {
  liquid::World w = cylinder_under_tap(0, false);
  double l = 0, r = 0;
  ASSERT_TRUE(air_column(w, w.vessel_id(0), &l, &r));
  EXPECT_NEAR(l, 12.0, 1e-9);  // empty: the whole depth
  EXPECT_NEAR(r, 3.0, 0.01);   // the rim polygon's area is a circle's to its tessellation
  for (int i = 0; i < 240; ++i) w.step();
  ASSERT_TRUE(air_column(w, w.vessel_id(0), &l, &r));
  const double level = w.vessel(w.vessel_id(0)).level;
  EXPECT_GT(level, -6.0);
  EXPECT_NEAR(l, 6.0 - level, 1e-9);
}

TEST(Cues, ABoxsMouthIsTheCircleOfItsArea) {
  liquid::World w;
  liquid::VesselDef v = liquid::default_vessel_def();
  v.shape = geometry::parse_shape("box:w=6,h=10,d=4");
  w.add_vessel(v);
  double l = 0, r = 0;
  ASSERT_TRUE(air_column(w, w.vessel_id(0), &l, &r));
  EXPECT_NEAR(r, std::sqrt(24.0 / kPi), 1e-9);
  EXPECT_NEAR(l, 10.0, 1e-9);
}

TEST(Cues, CatchRateFollowsTheTapAndReadingChangesNothing) {
  liquid::World read = cylinder_under_tap(0, false), unread = cylinder_under_tap(0, false);
  CueReader reader;
  double caught = 0;
  int frames = 0;
  for (int frame = 0; frame < 120; ++frame) {
    read.step();
    read.step();
    unread.step();
    unread.step();
    const FrameCues c = reader.read(read);
    ASSERT_EQ(c.vessels.size(), 1u);
    if (frame >= 60) {  // the stream has long arrived
      caught += c.vessels[0].catch_rate_cc_s;
      ++frames;
    }
    EXPECT_EQ(c.spill_rate_cc_s, 0.0);
  }
  EXPECT_NEAR(caught / frames, 20.0, 2.0);
  EXPECT_EQ(read.state_hash(), unread.state_hash());
}

TEST(Cues, AStreamBesideTheCupIsALandingNotACatch) {
  liquid::World w = cylinder_under_tap(10, true);
  CueReader reader;
  double spill = 0, caught = 0;
  for (int frame = 0; frame < 120; ++frame) {
    w.step();
    w.step();
    const FrameCues c = reader.read(w);
    if (frame >= 60) {
      spill += c.spill_rate_cc_s / 60;
      caught += c.vessels.at(0).catch_rate_cc_s;
    }
  }
  EXPECT_NEAR(spill, 20.0, 2.0);  // a second's landing at 20 cc/s
  EXPECT_EQ(caught, 0.0);
}

TEST(Cues, AVesselTippedPastSixtyDegreesIsNoResonator) {
  liquid::World w = cylinder_under_tap(0, false);
  geometry::Pose p;
  p.orientation.phi = 70 * kDegree;
  w.set_pose(w.vessel_id(0), p);
  w.step();
  double l = 0, r = 0;
  EXPECT_FALSE(air_column(w, w.vessel_id(0), &l, &r));
  CueReader reader;
  EXPECT_TRUE(reader.read(w).vessels.empty());
  p.orientation.phi = 30 * kDegree;
  w.set_pose(w.vessel_id(0), p);
  w.step();
  EXPECT_TRUE(air_column(w, w.vessel_id(0), &l, &r));
  EXPECT_GT(l, 11.0);  // empty, tilted: a little longer than the axis (the level plane is lower)
}

}  // namespace
}  // namespace pourlab::audio
