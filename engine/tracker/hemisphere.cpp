// Following the receiver across the hemisphere's boundary (tracker.hpp, HemisphereUnfolder).
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

Eigen::Vector3d HemisphereUnfolder::unfold(const Eigen::Vector3d& reported) {
  if (!on_) return reported;
  if (has_last_) {
    const bool near_plane = std::abs(last_.dot(h_)) < 0.25 * last_.norm();
    const double to_mirror = (reported + last_).norm(), to_same = (reported - last_).norm();
    // A real step is small; a mirror jump lands next to -last while far from last.
    if (near_plane && to_mirror < to_same && to_mirror < max_step_) crossed_ = !crossed_;
  }
  last_ = reported;
  has_last_ = true;
  return crossed_ ? Eigen::Vector3d(-reported) : reported;
}

}  // namespace pourlab::tracker
