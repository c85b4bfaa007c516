#pragma once
// Text into HTML and SVG (the report): every character that could open markup or end an
// attribute is escaped, so a trainee named <script> is shown as typed and runs nothing.
#include <string>
#include <string_view>

namespace pourlab::records {

/// & < > " ' as entities; control characters (which a name cannot hold, but a task title
/// might) as U+FFFD.
std::string html_escaped(std::string_view text);
/// A number for display: fixed `decimals`, "-" for a non-finite value.
std::string number_text(double value, int decimals);

}  // namespace pourlab::records
