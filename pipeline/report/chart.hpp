#pragma once
// A figure as data: panels of lines (with error bars and vertical markers) or of grains drawn as
// discs coloured by a value, with axes that say their quantity and unit. One renderer
// (report/chart_render.cpp, cairo) draws it as SVG and as PNG, so both formats show the same.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gsx::report {

struct Axis {
  Axis(std::string label_ = {}, bool log_ = false) : label(std::move(label_)), log(log_) {}
  std::string label;  // quantity and unit, e.g. "time since start of shear (ms)"
  bool log = false;
  std::optional<double> min, max;  // unset: from the data
};

struct Line {
  std::string label;  // in the legend; empty: not listed
  std::vector<double> x, y;
  std::vector<double> y_error;  // empty, or one half-width per point (drawn as error bars)
  bool right_axis = false;      // against the panel's right axis
  bool points = false;          // markers at the points instead of a line
};

// A vertical line at x with a short label at its top (a slip's start and end).
struct Marker {
  double x = 0;
  std::string label;
};

// Grains as discs of their radius at (x, y), coloured by value on a perceptually uniform,
// colour-blind-safe scale (viridis) with a colour bar; x and y at equal scale.
struct Discs {
  std::vector<double> x, y, radius, value;
  std::string value_label;  // the colour bar's
  bool log_scale = false;   // colour by log10(value); values <= 0 take the bottom colour
  std::optional<double> min, max;
};

struct Panel {
  std::string title;
  Axis x, y;
  std::optional<Axis> right;  // a second y axis for Line::right_axis
  std::vector<Line> lines;
  std::vector<Marker> markers;
  std::optional<Discs> discs;
};

struct Chart {
  std::string title;
  std::vector<Panel> panels;  // laid out in `columns` columns, row by row
  int columns = 1;
  double width = 504;         // points (7 in); a paper column is ~3.4 in
  double panel_height = 190;  // points per row of panels
};

struct Rgb {
  double r = 0, g = 0, b = 0;
};
// viridis at t in [0, 1] (clamped).
Rgb viridis(double t);

// A digest of everything the chart shows: equal digests draw equal figures.
std::string chart_digest(const Chart& chart);

// Where a panel's data are drawn, in points from the chart's top left corner.
struct Area {
  double x = 0, y = 0, w = 0, h = 0;
};
Area plot_area(const Chart& chart, std::size_t panel);

// The bytes of the chart's SVG file and PNG file (at `scale` pixels per point: 2 gives 1008
// pixels across the default width). Throw std::runtime_error when cairo fails.
std::string render_svg(const Chart& chart);
std::string render_png(const Chart& chart, double scale = 2.0);
// The PNG's size in pixels for a chart, as write_png makes it.
std::pair<int, int> png_size(const Chart& chart, double scale = 2.0);

}  // namespace gsx::report
