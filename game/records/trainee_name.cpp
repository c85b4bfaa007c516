#include "records/trainee_name.hpp"

#include <cstdint>

#include "core/errors.hpp"
#include "core/text_quote.hpp"
#include "core/utf8.hpp"

namespace pourlab::records {

std::string trainee_name_problem(std::string_view name) {
  std::size_t chars = 0;
  bool blank = true;
  for (std::size_t i = 0; i < name.size();) {
    char32_t cp = 0;
    const std::size_t n = utf8_sequence(name, i, cp);
    if (n == 0) return "is not valid UTF-8 (byte " + std::to_string(i) + ")";
    if (cp < 0x20 || (cp >= 0x7F && cp < 0xA0))
      return "holds a control character (a name is one line of text)";
    if (cp != ' ' && cp != 0xA0 && cp != 0x3000) blank = false;
    ++chars;
    i += n;
  }
  if (blank) return "is empty (type the trainee's name)";
  if (chars > kMaxTraineeNameChars)
    return "is " + std::to_string(chars) + " characters long; a name may have at most " +
           std::to_string(kMaxTraineeNameChars);
  return {};
}

void check_trainee_name(std::string_view name) {
  const std::string problem = trainee_name_problem(name);
  if (!problem.empty()) throw InputError("--trainee " + quote(name, 60) + ": " + problem);
}

}  // namespace pourlab::records
