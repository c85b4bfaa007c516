// Flat 2D shapes and text (painter.hpp).
#include "render/painter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/utf8.hpp"

namespace pourlab::render {

void Painter::tri(float x0, float y0, float x1, float y1, float x2, float y2, const float c[4]) {
  out.push_back({x0, y0, wu, wv, c[0], c[1], c[2], c[3]});
  out.push_back({x1, y1, wu, wv, c[0], c[1], c[2], c[3]});
  out.push_back({x2, y2, wu, wv, c[0], c[1], c[2], c[3]});
}

void Painter::rect(float x0, float y0, float x1, float y1, const float c[4]) {
  tri(x0, y0, x1, y0, x1, y1, c);
  tri(x0, y0, x1, y1, x0, y1, c);
}

void Painter::picture(const std::shared_ptr<const Image>& image, float x0, float y0, float x1, float y1) {
  if (!image || pictures == nullptr) return;
  pictures->push_back({out.size(), image});
  const auto corner = [&](float x, float y, float u, float v) { out.push_back({x, y, u, v, 1, 1, 1, 1}); };
  corner(x0, y0, 0, 0);
  corner(x1, y0, 1, 0);
  corner(x1, y1, 1, 1);
  corner(x0, y0, 0, 0);
  corner(x1, y1, 1, 1);
  corner(x0, y1, 0, 1);
}

void Painter::disc(float cx, float cy, float r, const float c[4]) {
  constexpr int n = 40;
  for (int i = 0; i < n; ++i) {
    const float a0 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / n;
    const float a1 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i + 1) / n;
    tri(cx, cy, cx + r * std::cos(a0), cy + r * std::sin(a0), cx + r * std::cos(a1), cy + r * std::sin(a1), c);
  }
}

void Painter::ring(float cx, float cy, float r, float w, const float c[4]) {
  constexpr int n = 48;
  for (int i = 0; i < n; ++i) {
    const float a0 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / n;
    const float a1 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i + 1) / n;
    const float c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
    tri(cx + r * c0, cy + r * s0, cx + (r + w) * c0, cy + (r + w) * s0, cx + (r + w) * c1, cy + (r + w) * s1, c);
    tri(cx + r * c0, cy + r * s0, cx + (r + w) * c1, cy + (r + w) * s1, cx + r * c1, cy + r * s1, c);
  }
}

void Painter::line(float x0, float y0, float x1, float y1, float w, const float c[4]) {
  const float dx = x1 - x0, dy = y1 - y0;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len <= 0) return;
  const float nx = -dy / len * w * 0.5f, ny = dx / len * w * 0.5f;
  tri(x0 + nx, y0 + ny, x1 + nx, y1 + ny, x1 - nx, y1 - ny, c);
  tri(x0 + nx, y0 + ny, x1 - nx, y1 - ny, x0 - nx, y0 - ny, c);
}

ScreenBox Painter::panel_box(const std::vector<std::string>& lines, float x, float y, bool right, int size) const {
  if (lines.empty()) return {};
  float w = 0;
  for (const auto& l : lines) w = std::max(w, font.width(l, size));
  const float pad = 8;
  const float x0 = right ? x - w - 2 * pad : x;
  return {x0, y, x0 + w + 2 * pad, y + font.line_height(size) * static_cast<float>(lines.size()) + 2 * pad};
}

void Painter::panel(const std::vector<std::string>& lines, float x, float y, bool right, int size) {
  const ScreenBox b = panel_box(lines, x, y, right, size);
  if (b.empty()) return;
  const float bg[4] = {0.05f, 0.06f, 0.08f, 0.62f};
  rect(b.x0, b.y0, b.x1, b.y1, bg);
  const float fg[4] = {0.96f, 0.96f, 0.94f, 1.0f};
  const float pad = 8;
  float ty = y + pad;
  for (const auto& l : lines) {
    text(l, b.x0 + pad, ty, size, fg);
    ty += font.line_height(size);
  }
}

namespace {

// Japanese runs without spaces: a line may break beside any wide character (kana, kanji,
// fullwidth forms), but not before closing punctuation, which stays with what it closes.
bool breaks_beside(char32_t c) {
  return (c >= 0x2E80 && c <= 0x9FFF) || (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFF00 && c <= 0xFFEF);
}
bool closes(char32_t c) {
  for (char32_t k : U"、。，．」』）】〕！？：；ー・ぁぃぅぇぉっゃゅょァィゥェォッャュョ")
    if (c == k) return true;
  return false;
}

// A word cut where a line may break inside it (beside wide characters).
std::vector<std::string> break_pieces(const std::string& word) {
  std::vector<std::string> pieces;
  std::size_t start = 0;
  char32_t before = 0;
  for (std::size_t i = 0; i < word.size();) {
    const std::size_t at = i;
    const char32_t c = next_code_point(word, i);
    if (at > start && (breaks_beside(c) || breaks_beside(before)) && !closes(c)) {
      pieces.push_back(word.substr(start, at - start));
      start = at;
    }
    before = c;
  }
  pieces.push_back(word.substr(start));
  return pieces;
}

}  // namespace

std::vector<std::string> wrap_pixels(const Font& font, const std::string& text, int size, float width) {
  std::vector<std::string> out;
  std::string line;
  std::size_t i = 0;
  while (i <= text.size()) {
    const std::size_t end = std::min(text.find_first_of(" \n", i), text.size());
    const std::string word = text.substr(i, end - i);
    if (word.empty()) {  // a run of spaces, or a line break right after one
      if (end < text.size() && text[end] == '\n' && !line.empty()) {
        out.push_back(line);
        line.clear();
      }
      i = end + 1;
      continue;
    }
    bool first_piece = true;
    for (std::string piece : break_pieces(word)) {
      const std::string gap = first_piece && !line.empty() ? " " : "";
      first_piece = false;
      if (!line.empty() && font.width(line + gap + piece, size) > width) {
        out.push_back(line);
        line.clear();
      }
      // A piece wider than the line (a long path) is cut, at a character, where it stops fitting.
      while (line.empty() && font.width(piece, size) > width) {
        std::size_t n = previous_code_point_start(piece, piece.size());
        while (n > 0 && font.width(std::string_view(piece).substr(0, n), size) > width) n = previous_code_point_start(piece, n);
        if (n == 0) break;  // not even one character fits: it gets the line to itself
        out.push_back(piece.substr(0, n));
        piece.erase(0, n);
      }
      line += (line.empty() ? "" : gap) + piece;
    }
    if (end < text.size() && text[end] == '\n') {
      out.push_back(line);
      line.clear();
    }
    i = end + 1;
  }
  if (!line.empty()) out.push_back(line);
  return out;
}

std::string fit_line(const Font& font, const std::string& text, int size, float width) {
  if (font.width(text, size) <= width) return text;
  const std::string dots = "\u2026";
  const auto lines = wrap_pixels(font, text, size, std::max(1.0f, width - font.width(dots, size)));
  return (lines.empty() ? std::string() : lines.front()) + dots;
}

}  // namespace pourlab::render
