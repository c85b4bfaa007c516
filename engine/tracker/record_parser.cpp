// The record parser. A record is found by its header ('0', an accepted station, a valid
// status byte; in binary the one byte with bit 7 set), read at its exact length, and every
// field and terminator is checked. On any failure only the candidate's first byte is
// dropped and the search for a header resumes one byte later, so a truncated record does
// not take the valid record behind it down with it. Nothing that failed a check is ever
// returned.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "tracker/record_layout.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {
namespace {

bool valid_status(std::uint8_t c) { return c == ' ' || c == '@' || c == '*'; }

/// Parses one fixed-width field: right-aligned, optional leading spaces, an optional '-',
/// at least one digit, '.', exactly `decimals` digits. No separator exists between fields,
/// so "-0.9713" directly after " 13.95" is the next field, never part of this one.
bool parse_field(const std::uint8_t* p, int decimals, double& out) {
  int i = 0;
  while (i < kFieldWidth && p[i] == ' ') ++i;
  bool negative = false;
  if (i < kFieldWidth && p[i] == '-') {
    negative = true;
    ++i;
  }
  const int point = kFieldWidth - decimals - 1;
  if (i >= point) return false;  // no integer digit
  long value = 0;
  for (; i < point; ++i) {
    if (p[i] < '0' || p[i] > '9') return false;
    value = value * 10 + (p[i] - '0');
  }
  if (p[point] != '.') return false;
  long scale = 1;
  for (i = point + 1; i < kFieldWidth; ++i) {
    if (p[i] < '0' || p[i] > '9') return false;
    value = value * 10 + (p[i] - '0');
    scale *= 10;
  }
  out = static_cast<double>(negative ? -value : value) / static_cast<double>(scale);
  return true;
}

bool near_unit(double norm) { return std::abs(norm - 1.0) <= kQuaternionNormTolerance; }

void set_quaternion(Record& r, const Eigen::Quaterniond& q) {
  Eigen::Quaterniond n = q.normalized();
  if (n.w() < 0) n.coeffs() = -n.coeffs();  // one sign for the same rotation
  r.quaternion = {n.w(), n.x(), n.y(), n.z()};
}

}  // namespace

struct RecordParser::Impl {
  RecordFormat format;
  std::size_t length;
  std::vector<std::uint8_t> buffer;
  std::size_t head = 0;  // first byte not yet consumed
  ParserStats stats;

  bool header_ok(const std::uint8_t* p) const {
    return p[0] == '0' && format.stations.find(static_cast<char>(p[1])) != std::string::npos &&
           valid_status(p[2]);
  }

  /// Checks a complete ASCII candidate at p; on success fills r, else names the failure.
  std::optional<Reject> check_ascii(const std::uint8_t* p, Record& r) const {
    r = Record{};
    r.station = p[1] - '0';
    r.status = static_cast<char>(p[2]);
    const double unit = format.units == Units::inches ? kCmPerInch : 1.0;
    std::size_t at = kHeaderLength;
    bool have_attitude = false;
    std::array<Eigen::Vector3d, 3> cosines;
    int cosine_mask = 0;
    for (int item : format.items) {
      const ItemShape shape = item_shape(item);
      if (item == 0) {
        if (p[at] != ' ') return Reject::bad_terminator;
      } else if (item == 1) {
        if (p[at] != '\r' || p[at + 1] != '\n') return Reject::bad_terminator;
      } else {
        double v[4];
        for (int k = 0; k < shape.fields; ++k)
          if (!parse_field(p + at + static_cast<std::size_t>(k * kFieldWidth), shape.decimals, v[k]))
            return Reject::bad_field;
        if (item == 2) {
          for (int k = 0; k < 3; ++k) {
            r.position[k] = v[k] * unit;
            if (std::abs(r.position[k]) > kMaxPositionCm) return Reject::out_of_range;
          }
        } else if (item == 4) {
          if (std::abs(v[0]) > kMaxAngleDeg || std::abs(v[1]) > 90.0 || std::abs(v[2]) > kMaxAngleDeg)
            return Reject::out_of_range;
          r.has_euler = true;
          r.euler_deg = {v[0], v[1], v[2]};
          if (!have_attitude) set_quaternion(r, from_euler_deg(v[0], v[1], v[2]));
          have_attitude = true;
        } else if (item == 11) {
          for (int k = 0; k < 4; ++k)
            if (std::abs(v[k]) > 1.0) return Reject::out_of_range;
          const Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
          if (!near_unit(q.norm())) return Reject::bad_quaternion;
          if (!have_attitude) set_quaternion(r, q);
          have_attitude = true;
        } else {  // 5, 6, 7: the receiver's x, y or z axis in source coordinates
          const Eigen::Vector3d axis(v[0], v[1], v[2]);
          if (axis.cwiseAbs().maxCoeff() > 1.0) return Reject::out_of_range;
          if (!near_unit(axis.norm())) return Reject::bad_quaternion;
          cosines[item - 5] = axis;
          cosine_mask |= 1 << (item - 5);
        }
      }
      at += static_cast<std::size_t>(shape.bytes);
    }
    if (!have_attitude && cosine_mask == 7) {
      Eigen::Matrix3d m;
      m << cosines[0], cosines[1], cosines[2];
      if (!near_unit(m.determinant())) return Reject::bad_quaternion;
      set_quaternion(r, Eigen::Quaterniond(m));
    }
    return std::nullopt;
  }

  std::optional<Reject> check_binary(const std::uint8_t* p, Record& r) const {
    // Groups of 7 payload bytes (7, 7, 3), each followed by a byte whose bit i holds bit 7
    // of the group's i-th byte; every wire byte but the first has bit 7 clear.
    std::uint8_t payload[kBinaryPayload];
    std::size_t out = 0;
    for (std::size_t group = 0; group < 3; ++group) {
      const std::size_t start = group * 8;
      const std::size_t count = group < 2 ? 7 : 3;
      const std::uint8_t mask = p[start + count];
      if (mask & 0x80) return Reject::bad_bit7;
      if (mask >> count) return Reject::bad_bit7;  // bits for bytes that do not exist
      for (std::size_t i = 0; i < count; ++i) {
        const std::uint8_t b = p[start + i];
        if (start + i != 0 && (b & 0x80)) return Reject::bad_bit7;
        payload[out++] = static_cast<std::uint8_t>((b & 0x7f) | (((mask >> i) & 1) << 7));
      }
    }
    if (payload[0] != '0' || format.stations.find(static_cast<char>(payload[1])) == std::string::npos ||
        !valid_status(payload[2]))
      return Reject::bad_header;
    std::int16_t raw[7];
    for (int k = 0; k < 7; ++k)
      raw[k] = static_cast<std::int16_t>(payload[3 + 2 * k] | (payload[4 + 2 * k] << 8));
    r = Record{};
    r.station = payload[1] - '0';
    r.status = static_cast<char>(payload[2]);
    for (int k = 0; k < 3; ++k) r.position[k] = raw[k] * kBinaryPositionScale;
    const Eigen::Quaterniond q(raw[3] * kBinaryQuaternionScale, raw[4] * kBinaryQuaternionScale,
                               raw[5] * kBinaryQuaternionScale, raw[6] * kBinaryQuaternionScale);
    if (!near_unit(q.norm())) return Reject::bad_quaternion;
    set_quaternion(r, q);
    return std::nullopt;
  }

  bool is_start(std::size_t i) const {
    const std::uint8_t* p = buffer.data() + i;
    const std::size_t left = buffer.size() - i;
    if (format.encoding == Encoding::binary) return (p[0] & 0x80) != 0;
    if (p[0] != '0') return false;
    // A header cut off by the end of the buffer is a candidate until the rest arrives.
    if (left >= 2 && format.stations.find(static_cast<char>(p[1])) == std::string::npos) return false;
    if (left >= 3 && !valid_status(p[2])) return false;
    return true;
  }

  std::optional<Record> next() {
    Record r;
    while (true) {
      while (head < buffer.size() && !is_start(head)) {
        ++head;
        ++stats.skipped;
      }
      if (buffer.size() - head < length) {
        compact();
        return std::nullopt;
      }
      const std::uint8_t* p = buffer.data() + head;
      const auto failure = format.encoding == Encoding::binary ? check_binary(p, r) : check_ascii(p, r);
      if (!failure) {
        head += length;
        ++stats.records;
        return r;
      }
      ++stats.rejected[static_cast<int>(*failure)];
      ++head;  // drop only the candidate's first byte: a real header may lie inside it
    }
  }

  void compact() {
    if (head == 0) return;
    buffer.erase(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(head));
    head = 0;
  }
};

RecordParser::RecordParser(RecordFormat format) : impl_(std::make_unique<Impl>()) {
  validate(format);
  impl_->length = record_length(format);
  impl_->format = std::move(format);
  impl_->buffer.reserve(4096);
}
RecordParser::~RecordParser() = default;
RecordParser::RecordParser(RecordParser&&) noexcept = default;
RecordParser& RecordParser::operator=(RecordParser&&) noexcept = default;

void RecordParser::push(const std::uint8_t* data, std::size_t n) {
  impl_->stats.bytes += n;
  impl_->buffer.insert(impl_->buffer.end(), data, data + n);
}

std::optional<Record> RecordParser::next() { return impl_->next(); }

void RecordParser::clear() {
  impl_->buffer.clear();
  impl_->head = 0;
}

const ParserStats& RecordParser::stats() const { return impl_->stats; }
const RecordFormat& RecordParser::format() const { return impl_->format; }

}  // namespace pourlab::tracker
