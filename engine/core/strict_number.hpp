#pragma once
// Strict parsing of numbers a person types or a file holds: the whole token must be the
// number (no "2,5" read as 2, no "12abc", no empty string, no leading or trailing space),
// a floating-point value must be finite, an integer must fit its range. Each function throws
// InputError "WHAT: 'TOKEN' is not ..." naming what was being read (docs/conventions.md).
#include <cstdint>
#include <string>
#include <string_view>

namespace pourlab {

/// A finite double: "2.5", "-1e-3", "7". Refuses "", "nan", "inf", "2,5", "1x", " 1".
double parse_double(std::string_view token, const std::string& what);

/// A finite double in [lo, hi].
double parse_double_in(std::string_view token, const std::string& what, double lo, double hi);

/// A whole number in [lo, hi]: "42", "-3". Refuses "4.0", "1e3", "0x10", "", "+-1", overflow.
std::int64_t parse_int(std::string_view token, const std::string& what, std::int64_t lo, std::int64_t hi);

/// A whole number in [0, hi] that may use all 64 bits (a seed): "0", "18446744073709551615".
/// Refuses "-1" (which strtoull would wrap to 2^64 - 1), "", "1.0", overflow.
std::uint64_t parse_uint(std::string_view token, const std::string& what, std::uint64_t hi);

/// Whether `token` is a whole finite double (parse_double without the throw).
bool is_double(std::string_view token);

}  // namespace pourlab
