// Record layouts of the ISOTRAK II: which output-list items exist, how long each is on the
// wire, and the command that selects a list (docs/tracker.md, "Protocol as the driver speaks it").
#include <cmath>
#include <string>

#include "core/errors.hpp"
#include "tracker/record_layout.hpp"
#include "tracker/tracker.hpp"

namespace pourlab::tracker {

RecordFormat euler_ascii() { return {Encoding::ascii, {2, 4, 1}, Units::centimetres, "12"}; }
RecordFormat quaternion_ascii() { return {Encoding::ascii, {2, 11, 1}, Units::centimetres, "12"}; }
RecordFormat quaternion_binary() { return {Encoding::binary, {2, 11}, Units::centimetres, "12"}; }

ItemShape item_shape(int item) {
  switch (item) {
    case 0: return {0, 0, 1};
    case 1: return {0, 0, 2};
    case 2: return {3, 2, 21};
    case 4: return {3, 2, 21};
    case 5:
    case 6:
    case 7: return {3, 4, 21};
    case 11: return {4, 4, 28};
    default: return {-1, 0, 0};
  }
}

void validate(const RecordFormat& f) {
  const std::string where = "tracker record format";
  if (f.items.empty()) throw InputError(at(where, "empty output list"));
  bool position = false;
  for (int item : f.items) {
    if (item_shape(item).fields < 0)
      throw InputError(at(where, "output-list item " + std::to_string(item) +
                                     " is not supported; expected one of 0, 1, 2, 4, 5, 6, 7, 11"));
    if (item == 2) position = true;
  }
  if (!position) throw InputError(at(where, "the output list has no position (item 2)"));
  if (f.encoding == Encoding::binary && f.items != std::vector<int>{2, 11})
    throw InputError(at(where, "binary records are only known for the output list 2,11"));
  if (f.stations.empty()) throw InputError(at(where, "no station accepted"));
  for (char s : f.stations)
    if (s < '1' || s > '4') throw InputError(at(where, std::string("bad station '") + s + "'"));
}

std::size_t record_length(const RecordFormat& f) {
  if (f.encoding == Encoding::binary) return kBinaryRecordLength;
  std::size_t n = kHeaderLength;
  for (int item : f.items) n += static_cast<std::size_t>(item_shape(item).bytes);
  return n;
}

std::string output_list_command(const RecordFormat& f) {
  std::string s = "O";
  for (std::size_t i = 0; i < f.items.size(); ++i) {
    if (i) s += ',';
    s += std::to_string(f.items[i]);
  }
  return s + "\r";
}

Eigen::Quaterniond from_euler_deg(double az, double el, double roll) {
  const double k = M_PI / 180.0;
  return Eigen::Quaterniond(Eigen::AngleAxisd(az * k, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(el * k, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll * k, Eigen::Vector3d::UnitX()));
}

std::string_view describe(Reject r) {
  switch (r) {
    case Reject::bad_field: return "a field that is not a number";
    case Reject::out_of_range: return "a value out of range";
    case Reject::bad_quaternion: return "a quaternion far from unit length";
    case Reject::bad_terminator: return "a bad terminator";
    case Reject::bad_bit7: return "a byte with a wrong bit 7";
    case Reject::bad_header: return "a bad header";
    case Reject::count_: break;
  }
  return "?";
}

std::uint64_t ParserStats::rejected_total() const {
  std::uint64_t n = 0;
  for (auto r : rejected) n += r;
  return n;
}

}  // namespace pourlab::tracker
