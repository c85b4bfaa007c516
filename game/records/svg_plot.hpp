#pragma once
// The report's plots, as inline SVG made by the program (no script, no network): series of
// (x, y) points on axes with ticks, horizontal marks (a pass mark, a vessel's mark) and shaded
// x-ranges (where liquid was spilled). Text in it is escaped (html_text.hpp).
#include <string>
#include <vector>

namespace pourlab::records {

struct PlotSeries {
  std::string label;
  std::string colour;              // CSS colour
  std::vector<double> x, y;
  bool points = false;             // markers instead of a line (scores per attempt)
  std::vector<bool> filled;        // with points: filled (passed) or hollow, per point
};

struct PlotMark {
  double y = 0;
  std::string label;
};

struct Plot {
  std::string css_class;           // the <svg>'s class, for the tests and the style sheet
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotMark> marks;
  std::vector<std::pair<double, double>> shaded;  // x ranges
  std::string shaded_label;
  double y_min = 0;
  bool integer_x = false;          // x counts things (attempts): whole ticks only                // the y axis starts here (grows to fit the data and marks)
};

/// An <svg> element of `width` x `height` pixels.
std::string svg_plot(const Plot& plot, int width = 640, int height = 260);

}  // namespace pourlab::records
