#include "records/svg_plot.hpp"

#include <algorithm>
#include <cmath>

#include "records/html_text.hpp"

namespace pourlab::records {
namespace {

// A "nice" tick step (1, 2 or 5 x 10^k) giving about `n` ticks over `span`.
double tick_step(double span, int n) {
  if (!(span > 0)) return 1;
  const double raw = span / n, p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

}  // namespace

std::string svg_plot(const Plot& p, int width, int height) {
  constexpr double left = 56, right = 16, top = 28, bottom = 40;
  double x0 = 0, x1 = 1, y0 = p.y_min, y1 = p.y_min + 1;
  bool any = false;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if (!any) x0 = x1 = s.x[i];
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y1 = std::max(y1, s.y[i]);
      y0 = std::min(y0, s.y[i]);
      any = true;
    }
  for (const auto& m : p.marks) y1 = std::max(y1, m.y);
  if (x1 <= x0) x1 = x0 + 1;
  y1 += (y1 - y0) * 0.05;
  const double pw = width - left - right, ph = height - top - bottom;
  auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto Y = [&](double y) { return top + ph - (y - y0) / (y1 - y0) * ph; };
  auto n = [](double v) { return number_text(v, 1); };

  std::string o = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"" + html_escaped(p.css_class) + "\" width=\"" +
                  std::to_string(width) + "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
                  std::to_string(width) + " " + std::to_string(height) + "\" role=\"img\">";
  o += "<title>" + html_escaped(p.title) + "</title>";
  o += "<text x=\"" + n(left) + "\" y=\"18\" class=\"plot-title\">" + html_escaped(p.title) + "</text>";
  for (const auto& [a, b] : p.shaded)
    o += "<rect class=\"shaded\" x=\"" + n(X(a)) + "\" y=\"" + n(top) + "\" width=\"" + n(std::max(1.0, X(b) - X(a))) +
         "\" height=\"" + n(ph) + "\" fill=\"#f4b183\" opacity=\"0.5\"><title>" + html_escaped(p.shaded_label) +
         "</title></rect>";
  // Axes and ticks.
  o += "<g class=\"axes\" stroke=\"#444\" fill=\"none\"><path d=\"M" + n(left) + " " + n(top) + "V" + n(top + ph) + "H" +
       n(left + pw) + "\"/></g>";
  const double ys = tick_step(y1 - y0, 5);
  const double xs = p.integer_x ? std::max(1.0, std::round(tick_step(x1 - x0, 8))) : tick_step(x1 - x0, 8);
  for (double y = std::ceil(y0 / ys) * ys; y <= y1 + 1e-9; y += ys)
    o += "<text class=\"tick\" x=\"" + n(left - 6) + "\" y=\"" + n(Y(y) + 4) + "\" text-anchor=\"end\">" +
         number_text(y, ys < 1 ? 1 : 0) + "</text><path stroke=\"#ddd\" d=\"M" + n(left) + " " + n(Y(y)) + "H" +
         n(left + pw) + "\"/>";
  for (double x = std::ceil(x0 / xs) * xs; x <= x1 + 1e-9; x += xs)
    o += "<text class=\"tick\" x=\"" + n(X(x)) + "\" y=\"" + n(top + ph + 16) + "\" text-anchor=\"middle\">" +
         number_text(x, xs < 1 ? 1 : 0) + "</text>";
  o += "<text class=\"axis-label\" x=\"" + n(left + pw / 2) + "\" y=\"" + n(height - 6.0) + "\" text-anchor=\"middle\">" +
       html_escaped(p.x_label) + "</text>";
  o += "<text class=\"axis-label\" transform=\"translate(14 " + n(top + ph / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
       html_escaped(p.y_label) + "</text>";
  for (const auto& m : p.marks)
    o += "<g class=\"mark\"><path stroke=\"#c00\" stroke-dasharray=\"6 4\" d=\"M" + n(left) + " " + n(Y(m.y)) + "H" +
         n(left + pw) + "\"/><text x=\"" + n(left + pw - 4) + "\" y=\"" + n(Y(m.y) - 4) +
         "\" text-anchor=\"end\" fill=\"#c00\">" + html_escaped(m.label) + "</text></g>";
  for (const auto& s : p.series) {
    o += "<g class=\"series\" data-label=\"" + html_escaped(s.label) + "\">";
    if (s.points) {
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        const bool fill = i < s.filled.size() ? s.filled[i] : true;
        o += "<circle cx=\"" + n(X(s.x[i])) + "\" cy=\"" + n(Y(s.y[i])) + "\" r=\"4\" stroke=\"" + s.colour +
             "\" fill=\"" + (fill ? s.colour : std::string("white")) + "\"><title>" + number_text(s.y[i], 1) +
             "</title></circle>";
      }
    } else if (!s.x.empty()) {
      o += "<path fill=\"none\" stroke-width=\"2\" stroke=\"" + s.colour + "\" d=\"";
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
        o.append(i == 0 ? "M" : "L").append(n(X(s.x[i]))).append(" ").append(n(Y(s.y[i])));
      o += "\"/>";
    }
    o += "</g>";
  }
  // The legend, top right.
  double lx = left + pw;
  for (auto it = p.series.rbegin(); it != p.series.rend(); ++it) {
    lx -= 12 + 7.0 * static_cast<double>(std::min<std::size_t>(it->label.size(), 40));
    o += "<text class=\"legend\" x=\"" + n(lx) + "\" y=\"18\" fill=\"" + it->colour + "\">" + html_escaped(it->label) +
         "</text>";
  }
  o += "</svg>";
  return o;
}

}  // namespace pourlab::records
