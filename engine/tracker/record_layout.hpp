#pragma once
// Private to engine/tracker: the shapes of output-list items and binary scaling, shared by
// the parser, the encoder (the simulator's side) and the tests.
#include <cstddef>

namespace pourlab::tracker {

/// One output-list item in an ASCII record: `fields` numbers of 7 characters with
/// `decimals` digits after the point (0 fields for the separators), `bytes` on the wire.
struct ItemShape {
  int fields;    // -1 = unknown item
  int decimals;
  int bytes;
};
ItemShape item_shape(int item);

inline constexpr std::size_t kHeaderLength = 3;   // '0', station, status
inline constexpr int kFieldWidth = 7;             // Sxxx.xx or Sx.xxxx
inline constexpr std::size_t kBinaryPayload = 17; // header + 7 int16
inline constexpr std::size_t kBinaryRecordLength = 20;  // 7+1, 7+1, 3+1
/// Binary scale (VRPN): position = raw * 166.32 cm / 32767; quaternion = raw / 32767.
inline constexpr double kBinaryPositionScale = 166.32 / 32767.0;
inline constexpr double kBinaryQuaternionScale = 1.0 / 32767.0;
inline constexpr double kCmPerInch = 2.54;

/// Largest magnitudes the device sends; a field beyond them is corrupt.
inline constexpr double kMaxPositionCm = 999.99 * kCmPerInch;
inline constexpr double kMaxAngleDeg = 180.0;
/// |q| of a 4-decimal (or 1/32767-step) quaternion is within ~2e-4 of 1; allow noise.
inline constexpr double kQuaternionNormTolerance = 0.02;

}  // namespace pourlab::tracker
