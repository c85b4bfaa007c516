// Strict numbers at the command line (support_numbers.hpp).
#include "app/support_numbers.hpp"

#include <cmath>
#include <cstdio>

#include "core/errors.hpp"
#include "core/strict_number.hpp"

namespace pourlab::app {
namespace {

// The default as --help shows it: "%g" (so 0.5, not 0.500000).
std::string shown(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// A finite number, within [lo, hi] when a bound is given.
double read_number(const std::string& token, const std::string& name, double lo, double hi) {
  if (std::isinf(lo) && std::isinf(hi)) return parse_double(token, name);
  return parse_double_in(token, name, lo, hi);
}

}  // namespace

CLI::Option* add_read_option(CLI::App& cmd, const std::string& name, std::function<void(const std::string&)> read,
                             const std::string& help, const std::string& type, const std::string& default_text) {
  auto* option = cmd.add_option_function<std::string>(
      name,
      [read = std::move(read)](const std::string& s) {
        try {
          read(s);
        } catch (const InputError& e) {
          throw CLI::ValidationError(e.what());
        }
      },
      help);
  option->type_name(type);
  if (!default_text.empty()) option->default_str(default_text);
  return option;
}

std::int64_t read_whole(const std::string& token, const std::string& name, std::int64_t lo, std::int64_t hi) {
  return parse_int(token, name, lo, hi);
}

CLI::Option* add_seed_option(CLI::App& cmd, std::uint64_t& target, const std::string& help) {
  return add_read_option(
      cmd, "--seed", [&target](const std::string& s) { target = parse_uint(s, "--seed", UINT64_MAX); }, help, "UINT",
      std::to_string(target));
}

CLI::Option* add_number_option(CLI::App& cmd, const std::string& name, double& target, const std::string& help,
                               double lo, double hi) {
  return add_read_option(
      cmd, name, [&target, name, lo, hi](const std::string& s) { target = read_number(s, name, lo, hi); }, help,
      "FLOAT", shown(target));
}

CLI::Option* add_number_option(CLI::App& cmd, const std::string& name, std::optional<double>& target,
                               const std::string& help, double lo, double hi) {
  return add_read_option(
      cmd, name, [&target, name, lo, hi](const std::string& s) { target = read_number(s, name, lo, hi); }, help,
      "FLOAT", "");
}

CLI::Option* add_numbers_option(CLI::App& cmd, const std::string& name, std::vector<double>& target,
                                std::size_t count, const std::string& help, double lo, double hi) {
  std::string shown_default;
  for (double x : target) shown_default += (shown_default.empty() ? "" : " ") + shown(x);
  auto* option = cmd.add_option_function<std::vector<std::string>>(
      name,
      [&target, name, lo, hi](const std::vector<std::string>& tokens) {
        try {
          std::vector<double> values;
          for (const auto& t : tokens) values.push_back(read_number(t, name, lo, hi));
          target = std::move(values);
        } catch (const InputError& e) {
          throw CLI::ValidationError(e.what());
        }
      },
      help);
  option->expected(static_cast<int>(count))->type_name("FLOAT");
  if (!shown_default.empty()) option->default_str(shown_default);
  return option;
}

}  // namespace pourlab::app
