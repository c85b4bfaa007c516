// The mean pose of a still cup's records (tracker.hpp), for the calibration's steps.
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

void PoseAverage::add(const Record& r) {
  position_sum_ += r.position_cm();
  Eigen::Vector4d q = r.attitude().coeffs();
  if (count_ == 0) first_ = q;
  if (q.dot(first_) < 0) q = -q;  // the same attitude from the other hemisphere of S^3
  attitude_sum_ += q;
  ++count_;
}

Eigen::Vector3d PoseAverage::position() const {
  return count_ == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(position_sum_ / static_cast<double>(count_));
}

Eigen::Quaterniond PoseAverage::attitude() const {
  if (count_ == 0) return Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q;
  q.coeffs() = attitude_sum_.normalized();
  return q;
}

}  // namespace pourlab::tracker
