// opentrack's datagrams and the `opentrack:PORT` spec (opentrack.hpp).
#include <arpa/inet.h>

#include <bit>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/strict_number.hpp"
#include "core/text_quote.hpp"
#include "tracker/opentrack.hpp"

namespace pourlab::tracker {

namespace {

constexpr double kMaxPositionCm = 1e4;  // 100 m: no room a trainee stands in is larger
constexpr double kMaxAngleDeg = 180;

double read_le_double(const std::uint8_t* p) {
  // Little-endian on the wire whatever this machine is.
  std::uint64_t bits = 0;
  for (int i = 7; i >= 0; --i) bits = (bits << 8) | p[i];
  return std::bit_cast<double>(bits);
}

void write_le_double(double v, std::uint8_t* p) {
  std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i, bits >>= 8) p[i] = static_cast<std::uint8_t>(bits & 0xffu);
}

}  // namespace

std::string_view describe(PacketReject r) {
  switch (r) {
    case PacketReject::short_packet: return "short datagram (under 48 bytes)";
    case PacketReject::long_packet: return "long datagram (over 48 bytes)";
    case PacketReject::not_finite: return "a NaN or infinite value";
    case PacketReject::out_of_range: return "a value out of range (position over 100 m or an angle over 180 degrees)";
    case PacketReject::count_: break;
  }
  return "unknown";
}

std::variant<OpentrackPose, PacketReject> parse_opentrack_packet(const std::uint8_t* data, std::size_t n) {
  if (n < kOpentrackPacketBytes) return PacketReject::short_packet;
  if (n > kOpentrackPacketBytes) return PacketReject::long_packet;
  double v[6];
  for (int i = 0; i < 6; ++i) v[i] = read_le_double(data + 8 * i);
  for (double x : v)
    if (!std::isfinite(x)) return PacketReject::not_finite;
  for (int i = 0; i < 3; ++i)
    if (std::abs(v[i]) > kMaxPositionCm || std::abs(v[i + 3]) > kMaxAngleDeg) return PacketReject::out_of_range;
  return OpentrackPose{v[0], v[1], v[2], v[3], v[4], v[5]};
}

std::array<std::uint8_t, kOpentrackPacketBytes> encode_opentrack_packet(const OpentrackPose& pose) {
  std::array<std::uint8_t, kOpentrackPacketBytes> out{};
  const double v[6] = {pose.x, pose.y, pose.z, pose.yaw, pose.pitch, pose.roll};
  for (int i = 0; i < 6; ++i) write_le_double(v[i], out.data() + 8 * i);
  return out;
}

Eigen::Quaterniond from_opentrack_deg(double yaw, double pitch, double roll) {
  const double k = M_PI / 180.0;
  return (Eigen::AngleAxisd(yaw * k, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(pitch * k, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(roll * k, Eigen::Vector3d::UnitZ()))
      .normalized();
}

Record to_record(const OpentrackPose& pose) {
  Record r;
  r.station = 1;
  r.position = {pose.x, pose.y, pose.z};
  const Eigen::Quaterniond q = from_opentrack_deg(pose.yaw, pose.pitch, pose.roll);
  r.quaternion = {q.w(), q.x(), q.y(), q.z()};
  r.has_euler = true;
  r.euler_deg = {pose.yaw, pose.pitch, pose.roll};
  return r;
}

void validate(const OpentrackConfig& c) {
  const std::string where = "opentrack:" + std::to_string(c.port);
  if (c.port < 1 || c.port > 65535) throw InputError("opentrack: the UDP port must be 1-65535, not " + std::to_string(c.port));
  in_addr addr{};
  if (inet_pton(AF_INET, c.bind.c_str(), &addr) != 1)
    throw InputError(at(where, "bind=" + quote(c.bind, 100) + " is not an IPv4 address (e.g. 0.0.0.0 or 127.0.0.1)"));
  if (c.watchdog.count() <= 0) throw InputError(at(where, "the watchdog must be positive"));
}

bool is_opentrack_spec(const std::string& spec) {
  return spec == "opentrack" || spec.rfind("opentrack:", 0) == 0 || spec.rfind("opentrack,", 0) == 0;
}

OpentrackConfig opentrack_config_from_spec(const std::string& spec) {
  if (!is_opentrack_spec(spec))
    throw InputError(quote(spec) + ": expected opentrack[:PORT][,bind=ADDR], e.g. opentrack:4242");
  OpentrackConfig c;
  std::string rest = spec.substr(std::string("opentrack").size());
  std::stringstream parts(rest);
  std::string head;
  std::getline(parts, head, ',');
  if (!head.empty()) {  // ":PORT"
    const std::string port = head.substr(1);
    c.port = static_cast<int>(parse_int(port, quote(spec) + ": the UDP port", 1, 65535));
  }
  for (std::string option; std::getline(parts, option, ',');) {
    const auto eq = option.find('=');
    const std::string key = option.substr(0, eq), value = eq == std::string::npos ? "" : option.substr(eq + 1);
    if (key == "bind" && eq != std::string::npos) {
      c.bind = value;
    } else {
      throw InputError(quote(spec) + ": unknown option " + quote(option) + ", expected bind=ADDR");
    }
  }
  validate(c);
  return c;
}

}  // namespace pourlab::tracker
