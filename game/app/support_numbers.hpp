#pragma once
// Numbers typed at the command line, read strictly by every command (core/strict_number.hpp):
// the whole token is the number, finite, within its range. CLI11's own conversion is lenient
// -- "--steps -1" wrapped to 2^64 - 1 steps, "--seed -1" to 18446744073709551615, "--theta ''"
// read as 0, "--seconds nan" passed its range check (issue 23) -- so these options take the
// text and parse it here. A bad value is CLI11's ValidationError, which main prints as one
// line and exit 2: "--steps: '-1' is out of range [0, 1000000000]".
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace pourlab::app {

/// A whole number in [lo, hi] into `target` (int, long, ...).
template <class Int>
CLI::Option* add_whole_option(CLI::App& cmd, const std::string& name, Int& target, const std::string& help,
                              std::int64_t lo, std::int64_t hi);
/// The same for an option that may be absent (std::optional<Int>).
template <class Int>
CLI::Option* add_whole_option(CLI::App& cmd, const std::string& name, std::optional<Int>& target,
                              const std::string& help, std::int64_t lo, std::int64_t hi);

/// A seed: any whole number in [0, 2^64 - 1], never a negative one wrapped around.
CLI::Option* add_seed_option(CLI::App& cmd, std::uint64_t& target, const std::string& help);

/// A finite number in [lo, hi] (by default any finite number: no range to state).
CLI::Option* add_number_option(CLI::App& cmd, const std::string& name, double& target, const std::string& help,
                               double lo = -HUGE_VAL, double hi = HUGE_VAL);
CLI::Option* add_number_option(CLI::App& cmd, const std::string& name, std::optional<double>& target,
                               const std::string& help, double lo = -HUGE_VAL, double hi = HUGE_VAL);
/// Exactly `count` finite numbers in [lo, hi] (e.g. X Y Z).
CLI::Option* add_numbers_option(CLI::App& cmd, const std::string& name, std::vector<double>& target,
                                std::size_t count, const std::string& help, double lo = -HUGE_VAL, double hi = HUGE_VAL);

/// An option whose text is handed to `read`, which throws InputError for a bad value (turned
/// into CLI11's ValidationError here). `type` names the value in --help ("INT", "FLOAT").
CLI::Option* add_read_option(CLI::App& cmd, const std::string& name, std::function<void(const std::string&)> read,
                             const std::string& help, const std::string& type, const std::string& default_text);

/// Reads a whole number into any integer type (the range keeps it within the type).
std::int64_t read_whole(const std::string& token, const std::string& name, std::int64_t lo, std::int64_t hi);

template <class Int>
CLI::Option* add_whole_option(CLI::App& cmd, const std::string& name, Int& target, const std::string& help,
                              std::int64_t lo, std::int64_t hi) {
  return add_read_option(
      cmd, name, [&target, name, lo, hi](const std::string& s) { target = static_cast<Int>(read_whole(s, name, lo, hi)); },
      help, "INT", std::to_string(target));
}

template <class Int>
CLI::Option* add_whole_option(CLI::App& cmd, const std::string& name, std::optional<Int>& target,
                              const std::string& help, std::int64_t lo, std::int64_t hi) {
  return add_read_option(
      cmd, name, [&target, name, lo, hi](const std::string& s) { target = static_cast<Int>(read_whole(s, name, lo, hi)); },
      help, "INT", "");
}

}  // namespace pourlab::app
