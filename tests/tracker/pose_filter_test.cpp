// The One Euro smoothing and the prediction (tracker/pose_filter.hpp) on recorded noisy
// streams (tests/data/README.md) and synthetic ones: a still cup's jitter cut at least 5x,
// at most 10 ms added lag on a 30 cm/s move, and with prediction the drawn pose at most half
// as late as the raw one; nothing odd from odd input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "tracker/pose_filter.hpp"

using namespace pourlab;
using namespace pourlab::tracker;

namespace {

struct Recorded {
  double t;
  Eigen::Vector3d position;
  Eigen::Quaterniond attitude;
};

std::vector<Recorded> read_stream(const std::string& name) {
  std::ifstream in(std::string(POURLAB_SOURCE_ROOT) + "/tests/data/" + name);
  EXPECT_TRUE(in) << name;
  std::vector<Recorded> out;
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    const auto& p = j["position"];
    const auto& q = j["quaternion"];
    out.push_back({j["t"].get<double>(), {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()},
                   Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>())});
  }
  return out;
}

double rms_about_mean(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size()));
}

PoseFilterParams smoothing_only() {
  PoseFilterParams p;
  p.predict = false;
  return p;
}

}  // namespace

TEST(PoseFilter, StillCupJitterCutAtLeastFiveTimes) {
  const auto stream = read_stream("tracker_still_jitter.jsonl");
  ASSERT_GT(stream.size(), 300u);
  PoseFilter f(smoothing_only());
  std::vector<double> raw[3], smooth[3], raw_angle, smooth_angle;
  const Eigen::Quaterniond level = Eigen::Quaterniond::Identity();
  for (std::size_t i = 0; i < stream.size(); ++i) {
    f.add(stream[i].t, stream[i].position, stream[i].attitude);
    if (i < 60) continue;  // the first second: the filter settles from the first record
    for (int a = 0; a < 3; ++a) {
      raw[a].push_back(stream[i].position[a]);
      smooth[a].push_back(f.position()[a]);
    }
    raw_angle.push_back(stream[i].attitude.angularDistance(level));
    smooth_angle.push_back(f.attitude().angularDistance(level));
  }
  for (int a = 0; a < 3; ++a) {
    const double ratio = rms_about_mean(raw[a]) / rms_about_mean(smooth[a]);
    EXPECT_GE(ratio, 5.0) << "axis " << a << ": raw " << rms_about_mean(raw[a]) << " cm, smoothed "
                          << rms_about_mean(smooth[a]) << " cm";
    RecordProperty("position_jitter_ratio_axis" + std::to_string(a), std::to_string(ratio));
  }
  // The attitude's noise (about the level attitude, which is the truth): the mean angle away.
  double raw_mean = 0, smooth_mean = 0;
  for (std::size_t i = 0; i < raw_angle.size(); ++i) {
    raw_mean += raw_angle[i];
    smooth_mean += smooth_angle[i];
  }
  EXPECT_GE(raw_mean / smooth_mean, 5.0) << raw_mean / smooth_mean;

  // With the prediction on (the default) the still cup's velocity noise is projected over
  // the latency (28 ms on the wire at 19200 baud, plus an 8 ms age): still 3x less jitter.
  PoseFilter predicting;
  std::vector<double> predicted;
  for (std::size_t i = 0; i < stream.size(); ++i) {
    predicting.add(stream[i].t, stream[i].position, stream[i].attitude);
    if (i >= 60) predicted.push_back(predicting.predicted_position(0.036).x());
  }
  const double ratio = rms_about_mean(raw[0]) / rms_about_mean(predicted);
  EXPECT_GE(ratio, 3.0);
  RecordProperty("predicted_jitter_ratio_axis0", std::to_string(ratio));
}

TEST(PoseFilter, AddsAtMostTenMillisecondsOfLagOnAThirtyCmPerSecondMove) {
  const auto stream = read_stream("tracker_move_30cms_jitter.jsonl");
  ASSERT_GT(stream.size(), 300u);
  // The k-th record of the path is at y = -30 + 0.5 k (tests/data/README.md); the stream
  // began at an unknown k0, fitted here.
  // The path loops after 600 records: only the records before it starts again count.
  std::size_t end = 1;
  while (end < stream.size() && stream[end].position.y() > stream[end - 1].position.y() - 100) ++end;
  ASSERT_GT(end, 300u);
  double k0 = 0;
  for (std::size_t i = 0; i < end; ++i) k0 += (stream[i].position.y() + 30) / 0.5 - static_cast<double>(i);
  k0 = std::round(k0 / static_cast<double>(end));
  PoseFilter f(smoothing_only());
  double lag_cm = 0;
  int n = 0;
  for (std::size_t i = 0; i < end; ++i) {
    const double truth = -30 + 0.5 * (k0 + static_cast<double>(i));
    ASSERT_NEAR(stream[i].position.y(), truth, 0.6) << "record " << i << " is not the path's";
    f.add(stream[i].t, stream[i].position, stream[i].attitude);
    if (i < 60) continue;
    lag_cm += truth - f.position().y();
    ++n;
  }
  const double lag_ms = lag_cm / n / 30.0 * 1e3;
  EXPECT_LE(lag_ms, 10.0);
  EXPECT_GE(lag_ms, 0.0);  // a low-pass trails, never leads
  RecordProperty("added_lag_ms", std::to_string(lag_ms));
}

TEST(PoseFilter, PredictionHalvesTheDrawnLag) {
  // The ISOTRAK at 19200 baud: a 54-byte record takes 28.1 ms on the wire; 60 records a
  // second; frames at 60 Hz at another phase. The true cup moves at 30 cm/s.
  const double transfer = 54 * 10.0 / 19200, v = 30;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.1);
  PoseFilter f;  // smoothing and prediction, the defaults
  double raw_lag = 0, drawn_lag = 0;
  int n = 0;
  std::size_t next = 0;  // the next record to arrive
  for (int frame = 0; frame < 600; ++frame) {
    const double now = (frame + 0.37) / 60.0;
    double measured = -1;
    while ((static_cast<double>(next) / 60.0) + transfer <= now) {
      measured = static_cast<double>(next) / 60.0;
      f.add(measured + transfer, {v * measured + noise(rng), noise(rng), noise(rng)}, Eigen::Quaterniond::Identity());
      ++next;
    }
    if (next == 0 || frame < 60) continue;
    const double last_measured = static_cast<double>(next - 1) / 60.0, arrival = last_measured + transfer;
    const double truth = v * now;
    raw_lag += now - last_measured;  // the raw pose is the truth at its measurement
    drawn_lag += (truth - f.predicted_position(transfer + (now - arrival)).x()) / v;
    ++n;
  }
  raw_lag /= n;
  drawn_lag /= n;
  EXPECT_GT(raw_lag, 0.03);
  EXPECT_LE(std::abs(drawn_lag), 0.5 * raw_lag) << "raw " << raw_lag * 1e3 << " ms, drawn " << drawn_lag * 1e3 << " ms";
  RecordProperty("raw_lag_ms", std::to_string(raw_lag * 1e3));
  RecordProperty("drawn_lag_ms", std::to_string(drawn_lag * 1e3));
}

TEST(PoseFilter, PredictsTurnsToo) {
  // A steady turn of 90 degrees a second about y, no noise: the predicted attitude leads the
  // smoothed one by about the latency's angle.
  PoseFilter f;
  const double w = M_PI / 2;
  for (int k = 0; k <= 120; ++k) {
    const double t = k / 60.0;
    f.add(t, Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(w * t, Eigen::Vector3d::UnitY())));
  }
  const Eigen::Quaterniond truth_later(Eigen::AngleAxisd(w * (2.0 + 0.03), Eigen::Vector3d::UnitY()));
  const double smoothed_error = f.attitude().angularDistance(truth_later);
  const double predicted_error = f.predicted_attitude(0.03).angularDistance(truth_later);
  EXPECT_LT(predicted_error, 0.5 * smoothed_error) << predicted_error << " vs " << smoothed_error;
  EXPECT_NEAR(f.angular_velocity().y(), w, 0.05 * w);
}

TEST(PoseFilter, OddInputChangesNothingOrStaysBounded) {
  PoseFilter f;
  EXPECT_TRUE(f.empty());
  f.add(1.0, {1, 2, 3}, Eigen::Quaterniond::Identity());
  EXPECT_EQ(f.position(), Eigen::Vector3d(1, 2, 3));  // the first record passes as it is
  f.add(2.0, {std::nan(""), 0, 0}, Eigen::Quaterniond::Identity());
  f.add(2.0, {0, 0, 0}, Eigen::Quaterniond(std::nan(""), 0, 0, 0));
  f.add(std::nan(""), {0, 0, 0}, Eigen::Quaterniond::Identity());
  EXPECT_EQ(f.position(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(f.predicted_position(std::nan("")).allFinite());
  // Read together, so the same arrival: the later record still moves the pose, a little.
  f.add(1.0, {1.5, 2, 3}, Eigen::Quaterniond::Identity());
  EXPECT_GT(f.position().x(), 1.0);
  EXPECT_LT(f.position().x(), 1.5);
  // A spin at 20 rad/s sampled at 60 Hz stays a finite unit attitude.
  for (int k = 1; k < 600; ++k) {
    const double t = 1.0 + k / 60.0;
    f.add(t, {std::sin(t) * 50, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(20 * t, Eigen::Vector3d::UnitX())));
    ASSERT_TRUE(f.position().allFinite());
    ASSERT_NEAR(f.predicted_attitude(0.05).norm(), 1.0, 1e-9);
  }
  f.reset();
  EXPECT_TRUE(f.empty());
  PoseFilterParams bad;
  bad.min_cutoff_hz = 0;
  EXPECT_THROW(PoseFilter{bad}, InputError);
  bad = {};
  bad.beta = -1;
  EXPECT_THROW(PoseFilter{bad}, InputError);
}
