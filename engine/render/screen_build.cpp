// The screens of the 2D layer (screen_build.hpp): laid out here rather than by the view, since
// only the renderer knows how wide a line of text is.
#include "render/screen_build.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "render/painter.hpp"

namespace pourlab::render {

namespace {

constexpr float kText[4] = {0.96f, 0.96f, 0.94f, 1.0f};
constexpr float kMuted[4] = {0.68f, 0.72f, 0.78f, 1.0f};
constexpr float kAccent[4] = {1.0f, 0.86f, 0.45f, 1.0f};
constexpr float kGood[4] = {0.40f, 0.88f, 0.48f, 1.0f};
constexpr float kBad[4] = {0.98f, 0.45f, 0.38f, 1.0f};
constexpr float kCardBg[4] = {0.07f, 0.08f, 0.11f, 0.92f};
constexpr float kRule[4] = {0.45f, 0.48f, 0.55f, 0.6f};

const float* tone_colour(Tone t) { return t == Tone::good ? kGood : t == Tone::bad ? kBad : kAccent; }

// The card's contents from its top-left corner (x, 0); returns the height used. Drawn into a
// painter of its own so the background can go under it once its height is known.
float lay_out_card(const Card& c, Painter& p, float x, float w) {
  const Font& f = p.font;
  const float ls = f.line_height(0), ll = f.line_height(1);
  const float pad = 24;
  float y = pad;
  const float tx = x + pad, tw = w - 2 * pad;
  if (!c.kicker.empty()) {
    p.text(c.kicker, tx, y, 0, kMuted);
    y += ls;
  }
  if (!c.headline.empty()) {
    p.text(c.headline, tx, y, 1, tone_colour(c.tone));
    if (!c.headline_note.empty()) {
      const float nw = f.width(c.headline_note, 1);
      p.text(c.headline_note, tx + tw - nw, y, 1, kText);
    }
    y += ll + 4;
  }
  p.rect(tx, y, tx + tw, y + 1.5f, kRule);
  y += 10;
  for (const auto& para : c.paragraphs) {
    for (const auto& l : wrap_pixels(f, para, 0, tw)) {
      p.text(l, tx, y, 0, kText);
      y += ls;
    }
    y += 6;
  }
  if (!c.table.empty()) {
    // Measured and points are right-aligned in columns as wide as their widest cell; the item
    // takes what is left and wraps in it.
    const auto cell = [](const std::vector<std::string>& row, std::size_t i) {
      return i < row.size() ? row[i] : std::string();
    };
    float w1 = f.width(cell(c.table_header, 1), 0), w2 = f.width(cell(c.table_header, 2), 0);
    for (const auto& row : c.table) {
      w1 = std::max(w1, f.width(cell(row, 1), 0));
      w2 = std::max(w2, f.width(cell(row, 2), 0));
    }
    const float gap = 28;
    const float item_w = std::max(80.0f, tw - w1 - w2 - 2 * gap - 12);
    const float c1 = tx + 6 + item_w + gap + w1, c2 = tx + tw - 6;
    if (!c.table_header.empty()) {
      p.text(cell(c.table_header, 0), tx + 6, y, 0, kMuted);
      p.text(cell(c.table_header, 1), c1 - f.width(cell(c.table_header, 1), 0), y, 0, kMuted);
      p.text(cell(c.table_header, 2), c2 - f.width(cell(c.table_header, 2), 0), y, 0, kMuted);
      y += ls + 2;
    }
    for (std::size_t r = 0; r < c.table.size(); ++r) {
      const auto& row = c.table[r];
      const auto item = wrap_pixels(f, cell(row, 0), 0, item_w);
      const float h = ls * static_cast<float>(std::max<std::size_t>(1, item.size())) + 4;
      const bool lost = r < c.table_lost.size() && c.table_lost[r];
      const float even[4] = {1, 1, 1, 0.04f}, odd[4] = {1, 1, 1, 0.08f}, tint[4] = {0.98f, 0.45f, 0.38f, 0.16f};
      p.rect(tx, y, tx + tw, y + h, lost ? tint : (r % 2 ? odd : even));
      float iy = y + 2;
      for (const auto& l : item) {
        p.text(l, tx + 6, iy, 0, kText);
        iy += ls;
      }
      p.text(cell(row, 1), c1 - f.width(cell(row, 1), 0), y + 2, 0, kText);
      p.text(cell(row, 2), c2 - f.width(cell(row, 2), 0), y + 2, 0, lost ? kBad : kGood);
      y += h;
    }
    y += 10;
  }
  if (!c.hints.empty()) {
    if (!c.hints_title.empty()) {
      p.text(c.hints_title, tx, y, 0, kAccent);
      y += ls;
    }
    for (const auto& hint : c.hints) {
      const auto lines = wrap_pixels(f, hint, 0, tw - 18);
      for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i == 0) p.disc(tx + 6, y + ls * 0.45f, 3, kAccent);
        p.text(lines[i], tx + 18, y, 0, kText);
        y += ls;
      }
    }
    y += 8;
  }
  if (c.plot && c.plot->t.size() >= 2 && c.plot->t.size() == c.plot->value.size()) {
    const CardPlot& pl = *c.plot;
    if (!pl.label.empty()) {
      p.text(pl.label, tx, y, 0, kMuted);
      y += ls;
    }
    const float ph = 100, left = tx + 48, right = tx + tw - 8, top = y + 4, bottom = y + 4 + ph;
    const double tmax = std::max(1e-6, pl.t.back());
    double vmax = pl.mark;
    for (double v : pl.value) vmax = std::max(vmax, v);
    vmax = std::max(1.0, vmax * 1.1);
    const auto X = [&](double t) { return left + static_cast<float>(t / tmax) * (right - left); };
    const auto Y = [&](double v) { return bottom - static_cast<float>(v / vmax) * ph; };
    const float frame[4] = {1, 1, 1, 0.05f};
    p.rect(left, top, right, bottom, frame);
    p.line(left, bottom, right, bottom, 1.5f, kRule);
    p.line(left, top, left, bottom, 1.5f, kRule);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", vmax);
    if (!pl.hide_scale) p.text(buf, left - 6 - f.width(buf, 0), top - 4, 0, kMuted);
    p.text("0", left - 6 - f.width("0", 0), bottom - ls + 2, 0, kMuted);
    std::snprintf(buf, sizeof buf, "%.1f s", tmax);
    p.text(buf, right - f.width(buf, 0), bottom + 2, 0, kMuted);
    if (pl.mark > 0) {
      const float my = Y(pl.mark);
      for (float dx = left; dx < right; dx += 12) p.line(dx, my, std::min(dx + 7, right), my, 1.5f, kBad);
      std::snprintf(buf, sizeof buf, "mark %.0f", pl.mark);
      p.text(buf, left + 6, my - ls, 0, kBad);
    }
    const float curve[4] = {0.45f, 0.7f, 1.0f, 1.0f};
    for (std::size_t i = 1; i < pl.t.size(); ++i)
      p.line(X(pl.t[i - 1]), Y(pl.value[i - 1]), X(pl.t[i]), Y(pl.value[i]), 2.5f, curve);
    y = bottom + ls + 6;
  }
  for (const auto& n : c.notes) {
    for (const auto& l : wrap_pixels(f, n, 0, tw)) {
      p.text(l, tx, y, 0, kMuted);
      y += ls;
    }
  }
  return y + pad - 6;
}

// The menu's column of cards at the left, each title, brief (three lines at most) and stats,
// and the exercise's picture at the card's left when the menu has pictures (an empty slot for
// a card without one, so the text of every card starts at the same x).
void lay_out_menu(const Scene& scene, Painter& p, float W, float footer_top) {
  const Font& f = p.font;
  const float ls = f.line_height(0);
  const float x = 16, w = std::clamp(W * 0.34f, std::min(260.0f, W - 32), 460.0f);
  const bool pictures = std::any_of(scene.menu.begin(), scene.menu.end(), [](const MenuItem& m) { return m.picture != nullptr; });
  // 16:9 like the window, about a third of the card: large enough to tell a bench from a tap.
  const float pic_w = pictures ? std::clamp(w * 0.3f, 72.0f, 150.0f) : 0, pic_h = pic_w * 9 / 16;
  const float tx = x + 16 + (pictures ? pic_w + 12 : 0);  // where a card's text starts
  float y = 16;
  if (!scene.menu_heading.empty()) {
    const float bg[4] = {0.05f, 0.06f, 0.08f, 0.8f};
    p.rect(x, y, x + w, y + f.line_height(1) + 12, bg);
    p.text(scene.menu_heading, x + 14, y + 6, 1, kAccent);
    y += f.line_height(1) + 20;
  }
  // Each card's brief (three lines at most) and height; when the chosen card would not fit,
  // the column starts further down the list so that it does (a menu longer than the screen
  // scrolls with the choice).
  std::vector<std::vector<std::string>> briefs;
  std::vector<float> heights;
  std::size_t chosen = 0;
  for (std::size_t i = 0; i < scene.menu.size(); ++i) {
    const auto& item = scene.menu[i];
    auto brief = wrap_pixels(f, item.brief, 0, x + w - 12 - tx);
    if (brief.size() > 3) {
      brief[2] = fit_line(f, brief[2] + " " + brief[3], 0, x + w - 12 - tx);
      brief.resize(3);
    }
    const float text_h = 14 + ls * static_cast<float>(1 + brief.size() + (item.stats.empty() ? 0 : 1)) + 10;
    heights.push_back(std::max(text_h, pictures ? pic_h + 20 : 0.0f));
    briefs.push_back(std::move(brief));
    if (item.chosen) chosen = i;
  }
  std::size_t first = 0;
  const auto fits = [&](std::size_t from) {
    float used = y;
    for (std::size_t i = from; i <= chosen; ++i) used += heights[i] + 8;
    return used <= footer_top;
  };
  while (first < chosen && !fits(first)) ++first;
  for (std::size_t i = first; i < scene.menu.size(); ++i) {
    const auto& item = scene.menu[i];
    const auto& brief = briefs[i];
    const float h = heights[i];
    if (y + h > footer_top - 8) break;  // the rest below the screen's edge
    const float bg[4] = {0.06f, 0.07f, 0.1f, item.chosen ? 0.95f : 0.72f};
    p.rect(x, y, x + w, y + h, bg);
    if (item.chosen) p.rect(x, y, x + 5, y + h, kAccent);
    if (pictures) {
      const float px = x + 16, py = y + 10;
      const float slot[4] = {0.02f, 0.02f, 0.03f, 1.0f};
      p.rect(px - 1, py - 1, px + pic_w + 1, py + pic_h + 1, item.chosen ? kAccent : slot);
      p.rect(px, py, px + pic_w, py + pic_h, slot);
      p.picture(item.picture, px, py, px + pic_w, py + pic_h);
      if (item.locked && item.picture) {  // muted like its title
        const float veil[4] = {0.06f, 0.07f, 0.1f, 0.6f};
        p.rect(px, py, px + pic_w, py + pic_h, veil);
      }
    }
    float ty = y + 10;
    // One line each, cut to the card (a long file name, stats in another language).
    p.text(fit_line(f, item.title, 0, x + w - (item.passed ? 36 : 12) - tx), tx, ty, 0, item.broken ? kBad : item.locked ? kMuted : item.chosen ? kAccent : kText);
    if (item.passed) {  // a tick, drawn: the HUD font has no check-mark glyph
      p.line(x + w - 30, ty + ls * 0.5f, x + w - 24, ty + ls * 0.8f, 3, kGood);
      p.line(x + w - 24, ty + ls * 0.8f, x + w - 12, ty + ls * 0.15f, 3, kGood);
    }
    ty += ls;
    for (const auto& l : brief) {
      p.text(l, tx, ty, 0, kMuted);
      ty += ls;
    }
    if (!item.stats.empty()) p.text(fit_line(f, item.stats, 0, x + w - 12 - tx), tx, ty, 0, item.locked ? kMuted : kGood);
    y += h + 8;
  }
}

}  // namespace

ScreenBox build_screens(const Scene& scene, int width, int height, const Font& font, std::vector<Vertex2D>& out,
                        const std::vector<ScreenBox>& keep_clear, std::vector<PictureRun>* pictures,
                        const std::vector<ScreenBox>& avoid) {
  Painter p(font, out, pictures);
  const float W = static_cast<float>(width), H = static_cast<float>(height);
  const float ls = font.line_height(0);
  ScreenBox box;

  // The footer first, so a card knows how much of the screen is left above it.
  float footer_top = H;
  if (!scene.footer.empty()) {
    // The keys come as groups separated by three spaces ("space: pause   r: start again"):
    // drawn with a clear gap between groups, and wrapped between groups, never inside one.
    std::vector<std::string> groups;
    for (std::size_t i = 0; i < scene.footer.size();) {
      const std::size_t end = std::min(scene.footer.find("   ", i), scene.footer.size());
      if (end > i) groups.push_back(scene.footer.substr(i, end - i));
      i = scene.footer.find_first_not_of(' ', end);
      if (i == std::string::npos) break;
    }
    const float gap = 36;
    std::vector<std::vector<std::string>> lines(1);
    std::vector<float> widths(1, 0.0f);
    for (const auto& g : groups) {
      const float gw = font.width(g, 0);
      if (!lines.back().empty() && widths.back() + gap + gw > W - 24) {
        lines.emplace_back();
        widths.push_back(0);
      }
      widths.back() += (lines.back().empty() ? 0 : gap) + gw;
      lines.back().push_back(g);
    }
    footer_top = H - ls * static_cast<float>(lines.size()) - 12;
    const float bg[4] = {0.04f, 0.05f, 0.07f, 0.8f};
    p.rect(0, footer_top, W, H, bg);
    float y = footer_top + 6;
    for (std::size_t l = 0; l < lines.size(); ++l) {
      float x = (W - widths[l]) * 0.5f;
      for (const auto& g : lines[l]) {
        // The key before its colon in the accent colour, what it does in white.
        const auto colon = g.find(':');
        const std::string key = colon == std::string::npos ? "" : g.substr(0, colon + 1);
        p.text(key, x, y, 0, kAccent);
        p.text(g.substr(key.size()), x + font.width(key, 0), y, 0, kText);
        x += font.width(g, 0) + gap;
      }
      y += ls;
    }
  }

  if (!scene.menu.empty()) lay_out_menu(scene, p, W, footer_top);

  if (scene.card) {
    const float dim[4] = {0.02f, 0.03f, 0.05f, 0.4f};
    p.rect(0, 0, W, footer_top, dim);
    // Centred and wide where that covers neither the held vessel nor the target; else to a
    // side and narrower (down to 460 px, which still holds the table's three columns), so the
    // trainee sees the cup and the mark beside the result; else wherever it covers them least.
    // Centred in the height above the footer, else at the top or the bottom of it; a card
    // taller than that starts at the top. A mark's label (`avoid`) is kept clear too where
    // some place covers no vessel and no label; a vessel always counts for more.
    std::vector<Vertex2D> body, trial;
    float least = 1e30f;
    for (const float want : {820.0f, 620.0f, 520.0f, 500.0f, 480.0f, 460.0f}) {
      const float cw = std::min(W - 24, want);
      for (const float x : {std::floor((W - cw) * 0.5f), W - 12 - cw, 12.0f}) {
        trial.clear();
        Painter tp(font, trial);
        const float h = lay_out_card(*scene.card, tp, x, cw);
        const float centred = std::floor(std::max(12.0f, (footer_top - h) * 0.5f));
        for (const float y : {centred, 12.0f, std::floor(std::max(12.0f, footer_top - 12 - h))}) {
          const ScreenBox b{x, y, x + cw, y + h};
          // What runs past the keys' bar is as bad as what covers a vessel: it cannot be read.
          float covered = std::max(0.0f, b.y1 - footer_top) * cw;
          for (const auto& k : keep_clear) covered += b.overlap(k);
          covered *= 1000;  // a pixel of a vessel outweighs any label
          for (const auto& a : avoid) covered += b.overlap(a);
          if (covered < least) {
            least = covered;
            box = b;
            body = trial;
          }
          if (least <= 0) break;
        }
        if (least <= 0) break;
      }
      if (least <= 0) break;
    }
    p.rect(box.x0, box.y0, box.x1, box.y1, kCardBg);
    const float edge[4] = {1, 1, 1, 0.12f};
    p.rect(box.x0, box.y0, box.x1, box.y0 + 3, tone_colour(scene.card->tone));
    p.line(box.x0, box.y1, box.x1, box.y1, 1, edge);
    for (auto v : body) {
      v.y += box.y0;
      out.push_back(v);
    }
  }

  if (!scene.tag.empty()) {
    const float tw = font.width(scene.tag, 1), lh = font.line_height(1);
    const float x = (W - tw) * 0.5f, y = 10;
    const float bg[4] = {0.85f, 0.35f, 0.1f, 0.85f};
    p.rect(x - 18, y, x + tw + 18, y + lh + 6, bg);
    p.text(scene.tag, x, y + 3, 1, kText);
  }

  if (!scene.help.empty()) {
    // Two columns: a tab splits a line into its key and what the key does.
    float kw = 0, rw = 0;
    for (const auto& l : scene.help) {
      const auto tab = l.find('\t');
      if (tab == std::string::npos) continue;
      kw = std::max(kw, font.width(l.substr(0, tab), 0));
      rw = std::max(rw, font.width(l.substr(tab + 1), 0));
    }
    float w = kw + 24 + rw;
    for (const auto& l : scene.help)
      if (l.find('\t') == std::string::npos) w = std::max(w, font.width(l, 0));
    w = std::min(w + 40, W - 20);
    const float h = ls * static_cast<float>(scene.help.size()) + 32;
    const float x = std::floor((W - w) * 0.5f), y = std::floor(std::max(8.0f, (footer_top - h) * 0.5f));
    const float bg[4] = {0.05f, 0.06f, 0.09f, 0.95f};
    p.rect(x, y, x + w, y + h, bg);
    p.rect(x, y, x + w, y + 3, kAccent);
    float ty = y + 16;
    for (std::size_t i = 0; i < scene.help.size(); ++i) {
      const std::string& l = scene.help[i];
      const auto tab = l.find('\t');
      if (tab == std::string::npos) {
        p.text(l, x + 20, ty, 0, i == 0 ? kAccent : kText);
      } else {
        p.text(l.substr(0, tab), x + 20, ty, 0, kAccent);
        p.text(l.substr(tab + 1), x + 20 + kw + 24, ty, 0, kText);
      }
      ty += ls;
    }
  }
  return box;
}

ScreenBox build_alert(const Alert& alert, int width, int /*height*/, const Font& font, std::vector<Vertex2D>& out,
                      float top) {
  Painter p(font, out);
  const float W = static_cast<float>(width);
  const float ls = font.line_height(0), ll = font.line_height(1);
  const float w = std::min(W - 24, 640.0f), pad = 20;
  const float sign = ll * 1.1f;  // the warning sign's side, beside the text
  const float tx_off = pad + sign + 18, tw = w - tx_off - pad;
  std::vector<std::string> reason = wrap_pixels(font, alert.reason, 0, tw);
  std::vector<std::string> note = wrap_pixels(font, alert.note, 0, tw);
  const float h = pad + ll + 6 + ls * static_cast<float>(reason.size() + note.size()) + (note.empty() ? 0 : 6) + pad;
  const float x = std::floor((W - w) * 0.5f), y = std::floor(top);
  const ScreenBox box{x, y, x + w, y + h};
  p.rect(box.x0, box.y0, box.x1, box.y1, kCardBg);
  p.rect(box.x0, box.y0, box.x1, box.y0 + 4, kAccent);
  const float edge[4] = {1, 1, 1, 0.12f};
  p.line(box.x0, box.y1, box.x1, box.y1, 1, edge);
  // The warning sign: an amber triangle with a dark "!" drawn as a bar and a dot.
  const float sx = x + pad, sy = y + pad + 2, cx = sx + sign * 0.5f;
  p.tri(cx, sy, sx + sign, sy + sign * 0.9f, sx, sy + sign * 0.9f, kAccent);
  const float ink[4] = {0.07f, 0.08f, 0.11f, 1.0f};
  p.rect(cx - sign * 0.05f, sy + sign * 0.3f, cx + sign * 0.05f, sy + sign * 0.62f, ink);
  p.disc(cx, sy + sign * 0.75f, sign * 0.06f, ink);
  const float tx = x + tx_off;
  float ty = y + pad;
  p.text(alert.headline, tx, ty, 1, kAccent);
  ty += ll + 6;
  for (const auto& l : reason) {
    p.text(l, tx, ty, 0, kText);
    ty += ls;
  }
  if (!note.empty()) ty += 6;
  for (const auto& l : note) {
    p.text(l, tx, ty, 0, kMuted);
    ty += ls;
  }
  return box;
}

}  // namespace pourlab::render
