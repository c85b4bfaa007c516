#pragma once
// The `tracker:PORT` input: the real cup. The serial driver reads the ISOTRAK II on its own
// thread; sample() takes the newest record without waiting (a seqlock), maps it through
// the calibration to the vessel's pose in the scene, and while the tracker is lost says
// so (valid = false), so the game pauses with the message and resumes by itself when the
// driver has reconnected.
#include <memory>
#include <optional>
#include <string>

#include "task/input.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::task {

class TrackerInput : public PoseInput {
 public:
  TrackerInput(tracker::TrackerConfig config, tracker::Calibration calibration);
  std::string name() const override;
  InputSample sample(double t, const geometry::Pose& current) override;
  /// The next streaming record is taken as the hand at `pose`'s position: from then on the
  /// vessel is offset by the difference, so a hand-over does not jump (the real cup's tilt
  /// stays absolute: it is the hand's).
  void re_anchor(const geometry::Pose& pose) override { anchor_ = pose; }
  const tracker::Tracker& device() const { return *tracker_; }
  const tracker::Calibration& calibration() const { return calibration_; }
  /// A new calibration (the in-game step's), used from the next sample on.
  void set_calibration(tracker::Calibration calibration);

 private:
  std::unique_ptr<tracker::Tracker> tracker_;
  tracker::Calibration calibration_;
  geometry::Orientation previous_;
  std::optional<geometry::Pose> anchor_;           // a hand-over waiting for the next record
  geometry::Vec3 offset_ = geometry::Vec3::Zero();  // added to the calibrated position  // keeps theta, psi continuous through singular poses
};

/// "tracker:PORT[,baud=B][,format=ascii|binary]" -> a TrackerInput with the calibration
/// at `calibration_path` (empty: the user's from `pourlab calibrate`, else the shipped
/// default under `root`). Throws InputError naming a bad spec or calibration file.
std::unique_ptr<PoseInput> make_tracker_input(const std::string& spec, const std::string& calibration_path,
                                              const std::string& root);

}  // namespace pourlab::task
