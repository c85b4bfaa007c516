// Greedy word wrap for the HUD's panels (view.hpp, wrap_text).
#include <string>
#include <vector>

#include "view/view.hpp"

namespace pourlab::view {

std::vector<std::string> wrap_text(const std::string& text, std::size_t width) {
  std::vector<std::string> out;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out.push_back(line);
      line.clear();
    }
    // A word wider than the panel (a long path in an error) cannot fit: cut it at the width.
    while (line.empty() && word.size() > width) {
      out.push_back(word.substr(0, width));
      word.erase(0, width);
    }
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char c : text) {
    if (c == ' ' || c == '\n') {
      flush_word();
      if (c == '\n' && !line.empty()) {
        out.push_back(line);
        line.clear();
      }
    } else {
      word += c;
    }
  }
  flush_word();
  if (!line.empty()) out.push_back(line);
  return out;
}

}  // namespace pourlab::view
