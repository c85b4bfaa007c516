#include "core/strict_number.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "core/errors.hpp"
#include "core/text_quote.hpp"

namespace pourlab {
namespace {

// "+5" -> "5"; "+-5" and "++5" -> "" (refused); anything else as it is.
std::string_view without_plus(std::string_view token) {
  if (token.empty() || token.front() != '+') return token;
  token.remove_prefix(1);
  if (!token.empty() && (token.front() == '+' || token.front() == '-')) return {};
  return token;
}

bool parse_whole_double(std::string_view token, double& out) {
  if (token.empty()) return false;
  // from_chars takes no leading '+'; a person may type one.
  const std::string_view body = without_plus(token);
  if (body.empty()) return false;
  const auto r = std::from_chars(body.data(), body.data() + body.size(), out, std::chars_format::general);
  return r.ec == std::errc() && r.ptr == body.data() + body.size() && std::isfinite(out);
}

// A bound as a person reads it: "600", "0.5", "1e+06" -- never std::to_string's 309 digits
// of a huge bound or its six decimals of a small one.
std::string shown(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

bool is_double(std::string_view token) {
  double v;
  return parse_whole_double(token, v);
}

double parse_double(std::string_view token, const std::string& what) {
  double v;
  if (!parse_whole_double(token, v))
    throw InputError(at(what, quote(token) + " is not a finite number"));
  return v;
}

double parse_double_in(std::string_view token, const std::string& what, double lo, double hi) {
  const double v = parse_double(token, what);
  if (!(v >= lo && v <= hi))
    throw InputError(at(what, quote(token) + " is out of range [" + shown(lo) + ", " + shown(hi) + "]"));
  return v;
}

std::int64_t parse_int(std::string_view token, const std::string& what, std::int64_t lo, std::int64_t hi) {
  std::int64_t v = 0;
  const std::string_view body = without_plus(token);
  const auto r = !body.empty() ? std::from_chars(body.data(), body.data() + body.size(), v)
                               : std::from_chars_result{body.data(), std::errc::invalid_argument};
  if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && r.ptr == body.data() + body.size() && (v < lo || v > hi)))
    throw InputError(at(what, quote(token) + " is out of range [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]"));
  if (r.ec != std::errc() || r.ptr != body.data() + body.size())
    throw InputError(at(what, quote(token) + " is not a whole number"));
  return v;
}

std::uint64_t parse_uint(std::string_view token, const std::string& what, std::uint64_t hi) {
  std::uint64_t v = 0;
  const std::string_view body = without_plus(token);
  // from_chars for an unsigned type refuses a leading '-', so "-1" is not a whole number here.
  const auto r = !body.empty() ? std::from_chars(body.data(), body.data() + body.size(), v)
                               : std::from_chars_result{body.data(), std::errc::invalid_argument};
  if (r.ec == std::errc::result_out_of_range || (r.ec == std::errc() && r.ptr == body.data() + body.size() && v > hi))
    throw InputError(at(what, quote(token) + " is out of range [0, " + std::to_string(hi) + "]"));
  if (r.ec != std::errc() || r.ptr != body.data() + body.size())
    throw InputError(at(what, quote(token) + " is not a whole number >= 0"));
  return v;
}

}  // namespace pourlab
