#pragma once
// A small SVG writer for line plots with a left and an optional right axis, enough for the
// paper's time-series figures without a plotting dependency.
#include <string>
#include <vector>

namespace gsx::report {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  bool right_axis = false;  // plotted against the right-hand axis
};

struct Plot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string right_label;  // empty: no right axis
  std::vector<Series> series;
  int width = 900;
  int height = 420;
};

std::string render_svg(const Plot& plot);
// About `count` round tick values covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace gsx::report
