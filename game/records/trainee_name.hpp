#pragma once
// A trainee's name is text a person typed (docs/records.md, "Trainee names"): any Unicode,
// quotes and markup included, stored exactly as given. Refused, with a message saying why:
// an empty or all-blank name, bytes that are not UTF-8, control characters (a name is one
// line), and more than kMaxTraineeNameChars characters (code points).
#include <cstddef>
#include <string>
#include <string_view>

namespace pourlab::records {

inline constexpr std::size_t kMaxTraineeNameChars = 200;

/// Empty when `name` may be stored; else why not, as a phrase ("is longer than ...").
std::string trainee_name_problem(std::string_view name);
/// Throws InputError "--trainee 'NAME...': PROBLEM" when trainee_name_problem says so.
void check_trainee_name(std::string_view name);

}  // namespace pourlab::records
