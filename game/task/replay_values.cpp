// Exact doubles as short tokens (replay_values.hpp explains the four forms and why).
#include "task/replay_values.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <system_error>

namespace pourlab::task::replay_values {
namespace {

// A delta token: prefix then a signed base-36 integer. The difference of two bit patterns
// taken modulo 2^64 and read as a signed 64-bit number is exact for every pair of values.
std::string delta_token(char prefix, std::uint64_t difference) {
  std::array<char, 24> buf{};
  buf[0] = prefix;
  const auto d = static_cast<std::int64_t>(difference);
  const auto r = std::to_chars(buf.data() + 1, buf.data() + buf.size(), d, 36);
  return std::string(buf.data(), r.ptr);
}

std::uint64_t predicted(const Column& c) { return 2 * c.b1 - c.b0; }

bool parse_delta(std::string_view digits, std::uint64_t& out) {
  if (digits.empty()) return false;
  // from_chars takes a leading '-' but not '+'; a lone '-' or "-+" is refused by it.
  std::int64_t d = 0;
  const auto* end = digits.data() + digits.size();
  const auto r = std::from_chars(digits.data(), end, d, 36);
  if (r.ec != std::errc{} || r.ptr != end) return false;
  // Upper-case digits would read the same; refuse them so a file has one spelling.
  for (char ch : digits)
    if (ch >= 'A' && ch <= 'Z') return false;
  out = static_cast<std::uint64_t>(d);
  return true;
}

}  // namespace

void encode(double value, Column& column, std::string& out) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  if (bits == column.b1) {
    out += '=';
    column.push(bits);  // as decode does: the column always holds the last two values
    return;
  }
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  std::string best(buf.data(), r.ptr);
  for (auto candidate : {delta_token('~', bits - column.b1),
                         delta_token('^', bits - predicted(column))}) {
    if (candidate.size() < best.size()) best = std::move(candidate);
  }
  out += best;
  column.push(bits);
}

std::optional<double> decode(std::string_view token, Column& column) {
  if (token.empty()) return std::nullopt;
  std::uint64_t bits = 0;
  if (token == "=") {
    bits = column.b1;
  } else if (token[0] == '~' || token[0] == '^') {
    std::uint64_t d = 0;
    if (!parse_delta(token.substr(1), d)) return std::nullopt;
    bits = (token[0] == '~' ? column.b1 : predicted(column)) + d;
  } else {
    // Decimal: only what to_chars writes (digits, '-', '.', 'e', '+'); from_chars would
    // also take "inf", "nan" and hex floats, which no writer produces.
    for (char ch : token) {
      const bool ok = (ch >= '0' && ch <= '9') || ch == '-' || ch == '.' || ch == 'e' || ch == '+';
      if (!ok) return std::nullopt;
    }
    double v = 0;
    const auto* end = token.data() + token.size();
    const auto r = std::from_chars(token.data(), end, v);
    if (r.ec != std::errc{} || r.ptr != end) return std::nullopt;
    bits = std::bit_cast<std::uint64_t>(v);
  }
  const double value = std::bit_cast<double>(bits);
  if (!std::isfinite(value)) return std::nullopt;
  column.push(bits);
  return value;
}

}  // namespace pourlab::task::replay_values
