#include "core/strict_number.hpp"

#include <charconv>
#include <cmath>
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
    throw InputError(at(what, quote(token) + " is out of range [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]"));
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

}  // namespace pourlab
