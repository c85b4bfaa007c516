#pragma once
// Exact doubles as short text tokens, for the pose columns of a replay file
// (docs/replay-format.md). Private to the replay format (replay_file.cpp and its tests).
//
// A column remembers the bit patterns of its last two values (b1 the last, b0 the one
// before; both start as the bits of +0.0). A value with bits b is written as the shortest of
//   =        b == b1 (unchanged; the commonest token: a cup held still, a spin never used)
//   DECIMAL  the shortest decimal that reads back to exactly b (std::to_chars), e.g. 12.5
//   ~D       b = b1 + D          (D a signed base-36 integer; bit patterns taken as uint64,
//                                 arithmetic modulo 2^64)
//   ^D       b = 2 b1 - b0 + D   (the linear prediction in bit space, plus D)
// preferring, on a tie, the order above. Smooth motion sampled at 120 Hz changes a value by
// a small fraction of itself per step, so its bit pattern moves by far less than 2^52 and D
// is much shorter than the 17 significant digits an arbitrary double needs; for motion of
// constant velocity within one binade ^D is near zero. Only finite values are written or read.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace pourlab::task::replay_values {

struct Column {
  std::uint64_t b1 = 0;  // bits of the last value
  std::uint64_t b0 = 0;  // bits of the one before
  void push(std::uint64_t bits) {
    b0 = b1;
    b1 = bits;
  }
};

/// Appends the token for `value` (finite) to `out` and pushes it into the column.
void encode(double value, Column& column, std::string& out);

/// Reads one token; on success pushes the value into the column and returns it. Returns
/// nothing for a token that is not one of the four forms or whose value is not finite,
/// leaving the column as it was.
std::optional<double> decode(std::string_view token, Column& column);

}  // namespace pourlab::task::replay_values
