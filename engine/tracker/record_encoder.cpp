// The device's side of the record format (see record_parser.cpp for the reading side).
#include "tracker/record_encoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>

#include "tracker/record_layout.hpp"

namespace pourlab::tracker {
namespace {

void field(std::string& out, double v, int decimals) {
  const double limit = decimals == 2 ? 999.99 : 9.9999;
  v = std::clamp(v, -limit, limit);
  char text[16];
  std::snprintf(text, sizeof text, decimals == 2 ? "%7.2f" : "%7.4f", v);
  out += text;
}

std::int16_t raw16(double v) {
  return static_cast<std::int16_t>(std::clamp(std::lround(v), -32767L, 32767L));
}

std::string binary(int station, char status, const DevicePose& pose, const Eigen::Quaterniond& q) {
  std::uint8_t payload[kBinaryPayload];
  payload[0] = '0';
  payload[1] = static_cast<std::uint8_t>('0' + station);
  payload[2] = static_cast<std::uint8_t>(status);
  const std::int16_t values[7] = {
      raw16(pose.position_cm.x() / kBinaryPositionScale), raw16(pose.position_cm.y() / kBinaryPositionScale),
      raw16(pose.position_cm.z() / kBinaryPositionScale), raw16(q.w() / kBinaryQuaternionScale),
      raw16(q.x() / kBinaryQuaternionScale),              raw16(q.y() / kBinaryQuaternionScale),
      raw16(q.z() / kBinaryQuaternionScale)};
  for (int k = 0; k < 7; ++k) {
    const auto u = static_cast<std::uint16_t>(values[k]);
    payload[3 + 2 * k] = static_cast<std::uint8_t>(u & 0xff);
    payload[4 + 2 * k] = static_cast<std::uint8_t>(u >> 8);
  }
  std::string out;
  std::size_t in = 0;
  for (std::size_t group = 0; group < 3; ++group) {
    const std::size_t count = group < 2 ? 7 : 3;
    std::uint8_t mask = 0;
    for (std::size_t i = 0; i < count; ++i, ++in) {
      mask = static_cast<std::uint8_t>(mask | (((payload[in] >> 7) & 1) << i));
      out += static_cast<char>(payload[in] & 0x7f);
    }
    out += static_cast<char>(mask);
  }
  out[0] = static_cast<char>(static_cast<std::uint8_t>(out[0]) | 0x80);  // the sync mark
  return out;
}

}  // namespace

std::string encode_record(const RecordFormat& format, int station, char status, const DevicePose& pose) {
  const Eigen::Quaterniond q = [&] {
    Eigen::Quaterniond r = from_euler_deg(pose.euler_deg.x(), pose.euler_deg.y(), pose.euler_deg.z());
    if (r.w() < 0) r.coeffs() = -r.coeffs();
    return r;
  }();
  if (format.encoding == Encoding::binary) return binary(station, status, pose, q);
  std::string out;
  out += '0';
  out += static_cast<char>('0' + station);
  out += status;
  const double unit = format.units == Units::inches ? 1.0 / kCmPerInch : 1.0;
  const Eigen::Matrix3d R = q.toRotationMatrix();
  for (int item : format.items) {
    switch (item) {
      case 0: out += ' '; break;
      case 1: out += "\r\n"; break;
      case 2:
        for (int k = 0; k < 3; ++k) field(out, pose.position_cm[k] * unit, 2);
        break;
      case 4:
        for (int k = 0; k < 3; ++k) field(out, pose.euler_deg[k], 2);
        break;
      case 5:
      case 6:
      case 7:
        for (int k = 0; k < 3; ++k) field(out, R(k, item - 5), 4);
        break;
      case 11:
        field(out, q.w(), 4);
        field(out, q.x(), 4);
        field(out, q.y(), 4);
        field(out, q.z(), 4);
        break;
      default: break;
    }
  }
  return out;
}

}  // namespace pourlab::tracker
