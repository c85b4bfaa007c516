#pragma once
// The tracker inputs: the real cup. `tracker:PORT` reads the ISOTRAK II on a serial line and
// `opentrack[:PORT]` opentrack's UDP output, each on its own thread (tracker::PoseSource);
// sample() takes the newest record without waiting (a seqlock), smooths it and predicts it
// over the input's latency (tracker::PoseFilter, unless `raw`), maps it through the
// calibration to the vessel's pose in the scene, and while the device is lost says so
// (valid = false), so the game pauses with the message and resumes by itself when the
// stream is back; after a loss the vessel eases from where it stood to the hand over
// kReconnectEaseSeconds (pose_ease.hpp) rather than jumping. What the world is given is
// what a recording keeps, so replays stay bit for bit whatever the filter and the ease did.
#include <memory>
#include <optional>
#include <string>

#include "task/input.hpp"
#include "task/pose_ease.hpp"
#include "tracker/pose_filter.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::task {

class TrackerInput : public PoseInput {
 public:
  /// `filter`: nullopt = the raw pose (--raw-pose).
  TrackerInput(std::unique_ptr<tracker::PoseSource> source, tracker::Calibration calibration,
               std::optional<tracker::PoseFilterParams> filter = tracker::PoseFilterParams{});
  /// The serial tracker with the raw pose (the tests' short form).
  TrackerInput(tracker::TrackerConfig config, tracker::Calibration calibration);
  std::string name() const override;
  InputSample sample(double t, const geometry::Pose& current) override;
  /// The next streaming record is taken as the hand at `pose`'s position: from then on the
  /// vessel is offset by the difference, so a hand-over does not jump (the real cup's tilt
  /// stays absolute: it is the hand's).
  void re_anchor(const geometry::Pose& pose) override {
    anchor_ = pose;
    ease_.cancel();  // the new vessel starts where it stands: nothing to ease from
  }
  const tracker::PoseSource& device() const { return *source_; }
  const tracker::Calibration& calibration() const { return calibration_; }
  /// A new calibration (the in-game step's), used from the next sample on.
  void set_calibration(tracker::Calibration calibration);
  /// The age of the record the last valid sample used, in seconds from its arrival (plus
  /// its time on the wire) to the sample: the input's latency, for the HUD.
  double last_latency() const { return last_latency_; }
  bool filtered() const { return filter_.has_value(); }
  /// The head station's newest position (TrackerConfig::head_station) mapped into the
  /// screen's frame by the calibration's axes, less its rest (the calibration's head_rest,
  /// else the first head record of the session).
  std::optional<Eigen::Vector3d> head_offset() const override;

 private:
  std::unique_ptr<tracker::PoseSource> source_;
  tracker::Calibration calibration_;
  std::optional<tracker::PoseFilter> filter_;
  std::uint64_t filtered_sequence_ = 0;  // the newest record given to the filter
  double last_latency_ = 0;
  geometry::Orientation previous_;  // keeps theta, psi continuous through singular poses
  std::optional<geometry::Pose> anchor_;           // a hand-over waiting for the next record
  geometry::Vec3 offset_ = geometry::Vec3::Zero();  // added to the calibrated position
  // Whether a valid pose was ever given: the first connection places the vessel at once
  // (nothing has been poured yet); a reconnection after that eases.
  bool streamed_ = false;
  bool lost_ = false;  // the last sample was invalid
  PoseEase ease_;
  mutable std::optional<Eigen::Vector3d> head_rest_;  // tracker frame: the calibration's, else the first record
};

/// "tracker:PORT[,baud=B][,format=ascii|binary][,head=N][,raw]" (head=N: the station on the
/// trainee's head, for the head-coupled view) or "opentrack[:PORT][,bind=ADDR][,raw]"
/// -> a TrackerInput with the calibration at `calibration_path` (empty: the user's from
/// `pourlab calibrate` for that device, else the shipped default under `root`). `raw` turns
/// the smoothing and prediction off. Throws InputError naming a bad spec or calibration file.
std::unique_ptr<PoseInput> make_tracker_input(const std::string& spec, const std::string& calibration_path,
                                              const std::string& root);

/// Whether `spec` names a tracker input (tracker:PORT or opentrack...).
bool is_tracker_spec(const std::string& spec);

}  // namespace pourlab::task
