// Draws a Chart with cairo: one drawing code for the SVG and the PNG surface.
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "report/chart.hpp"
#include "report/ticks.hpp"
#include "util/sha256.hpp"

namespace gsx::report {
namespace {

constexpr double kTitleHeight = 22;
constexpr double kFontSize = 9;
constexpr double kTickLength = 4;
constexpr const char* kFont = "DejaVu Sans";

// Okabe and Ito's colour-blind-safe palette.
constexpr Rgb kPalette[] = {{0.000, 0.447, 0.698}, {0.835, 0.369, 0.000}, {0.000, 0.620, 0.451},
                            {0.800, 0.475, 0.655}, {0.902, 0.624, 0.000}, {0.337, 0.706, 0.914},
                            {0.000, 0.000, 0.000}};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v, bool log) {
    if (!std::isfinite(v) || (log && v <= 0)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

// The axis' range: its limits where set, else the data's, padded, never empty.
Range finish(Range r, const Axis& axis, bool pad) {
  if (r.empty()) r = {axis.log ? 1.0 : 0.0, axis.log ? 10.0 : 1.0};
  if (axis.log) {
    r.lo = std::log10(r.lo);
    r.hi = std::log10(r.hi);
  }
  if (r.hi - r.lo < 1e-12 * std::max(1.0, std::abs(r.hi))) {
    const double half = r.lo == 0 ? 1.0 : 0.05 * std::abs(r.lo);
    r.lo -= half;
    r.hi += half;
  } else if (pad) {
    const double margin = 0.04 * (r.hi - r.lo);
    r.lo -= margin;
    r.hi += margin;
  }
  if (axis.min) r.lo = axis.log ? std::log10(*axis.min) : *axis.min;
  if (axis.max) r.hi = axis.log ? std::log10(*axis.max) : *axis.max;
  return r;
}

// Maps data to the page inside a rectangle; log axes map log10 of the value.
struct Scale {
  Range range;
  bool log = false;
  double from = 0, to = 1;  // page coordinates of range.lo and range.hi
  double operator()(double v) const {
    const double u = log ? std::log10(v) : v;
    return from + (u - range.lo) / (range.hi - range.lo) * (to - from);
  }
};

using Box = Area;

constexpr double kPlotLeft = 62, kPlotTop = 18, kPlotBottom = 34;
constexpr double kPlotRight = 14, kPlotRightWithAxis = 66;

Box cell_of(const Chart& chart, std::size_t k) {
  const auto columns = static_cast<std::size_t>(std::max(1, chart.columns));
  const double cell_w = chart.width / static_cast<double>(columns);
  return {static_cast<double>(k % columns) * cell_w,
          kTitleHeight + static_cast<double>(k / columns) * chart.panel_height, cell_w,
          chart.panel_height};
}

Box plot_of(const Panel& panel, const Box& cell) {
  const bool right = panel.right.has_value() || panel.discs.has_value();
  return {cell.x + kPlotLeft, cell.y + kPlotTop,
          cell.w - kPlotLeft - (right ? kPlotRightWithAxis : kPlotRight),
          cell.h - kPlotTop - kPlotBottom};
}

class Painter {
 public:
  explicit Painter(cairo_t* cr) : cr_(cr) {
    cairo_select_font_face(cr_, kFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, kFontSize);
  }
  void colour(const Rgb& c) { cairo_set_source_rgb(cr_, c.r, c.g, c.b); }
  double text_width(const std::string& s) {
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e.x_advance;
  }
  // Text anchored at (x, y): align 0 left, 0.5 centre, 1 right; y is the baseline.
  void text(const std::string& s, double x, double y, double align = 0, double rotate = 0) {
    cairo_save(cr_);
    cairo_translate(cr_, x, y);
    cairo_rotate(cr_, rotate);
    cairo_move_to(cr_, -align * text_width(s), 0);
    cairo_show_text(cr_, s.c_str());
    cairo_restore(cr_);
  }
  void line(double x0, double y0, double x1, double y1, double width = 0.8) {
    cairo_set_line_width(cr_, width);
    cairo_move_to(cr_, x0, y0);
    cairo_line_to(cr_, x1, y1);
    cairo_stroke(cr_);
  }
  cairo_t* cr() { return cr_; }

 private:
  cairo_t* cr_;
};

std::string tick_text(double value, bool log) {
  if (log) return fmt::format("1e{:d}", static_cast<int>(std::lround(value)));
  if (std::abs(value) < 1e-12) return "0";
  return fmt::format("{:g}", value);
}

std::vector<double> axis_ticks(const Range& r, bool log) {
  if (!log) return nice_ticks(r.lo, r.hi, 5);
  std::vector<double> ticks;
  const int step = std::max(1, static_cast<int>(std::ceil((r.hi - r.lo) / 6.0)));
  for (double k = std::ceil(r.lo); k <= r.hi + 1e-9; k += step) ticks.push_back(k);
  return ticks;
}

// A vertical axis at page x `at` (left: labels to the left); returns the labels' widest width.
double draw_y_axis(Painter& p, const Scale& s, const Box& plot, double at, bool left,
                   const std::string& label) {
  p.colour({0, 0, 0});
  double widest = 0;
  for (const double t : axis_ticks(s.range, s.log)) {
    if (t < s.range.lo - 1e-9 || t > s.range.hi + 1e-9) continue;
    const double y = s.from + (t - s.range.lo) / (s.range.hi - s.range.lo) * (s.to - s.from);
    const double dir = left ? -1 : 1;
    p.line(at, y, at + dir * kTickLength, y);
    const std::string text = tick_text(t, s.log);
    widest = std::max(widest, p.text_width(text));
    p.text(text, at + dir * (kTickLength + 2), y + 3, left ? 1 : 0);
  }
  // The label beyond the widest tick label, so the two never overlap.
  const double x =
      left ? at - kTickLength - 4 - widest - 4 : at + kTickLength + 4 + widest + 4 + kFontSize;
  p.text(label, x, plot.y + plot.h / 2, 0.5, -std::numbers::pi / 2);
  return widest;
}

void draw_x_axis(Painter& p, const Scale& s, const Box& plot, const std::string& label) {
  p.colour({0, 0, 0});
  const double y = plot.y + plot.h;
  for (const double t : axis_ticks(s.range, s.log)) {
    if (t < s.range.lo - 1e-9 || t > s.range.hi + 1e-9) continue;
    const double x = s.from + (t - s.range.lo) / (s.range.hi - s.range.lo) * (s.to - s.from);
    p.line(x, y, x, y + kTickLength);
    p.text(tick_text(t, s.log), x, y + kTickLength + kFontSize + 1, 0.5);
  }
  p.text(label, plot.x + plot.w / 2, y + kTickLength + 2 * kFontSize + 8, 0.5);
}

Range colour_range(const Discs& d) {
  Range r;
  for (const double v : d.value) r.add(v, d.log_scale);
  Axis axis{"", d.log_scale};
  axis.min = d.min;
  axis.max = d.max;
  return finish(r, axis, false);
}

double colour_position(const Range& r, bool log, double v) {
  if (log && v <= 0) return 0;
  const double u = log ? std::log10(v) : v;
  return std::clamp((u - r.lo) / (r.hi - r.lo), 0.0, 1.0);
}

struct MapFrame {
  Scale x, y;
  Box drawn;
};

// Draws the grains at equal scale in x and y, centred in `plot`, and the colour bar; returns the
// map's scales and the box it fills.
MapFrame draw_discs(Painter& p, const Discs& d, const Box& plot, const Box& bar) {
  Range xr, yr;
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    xr.add(d.x[i] - d.radius[i], false);
    xr.add(d.x[i] + d.radius[i], false);
    yr.add(d.y[i] - d.radius[i], false);
    yr.add(d.y[i] + d.radius[i], false);
  }
  if (xr.empty()) return {{}, {}, plot};
  // Equal scale in x and y, centred in the box.
  const double scale = std::min(plot.w / (xr.hi - xr.lo), plot.h / (yr.hi - yr.lo));
  const double x0 = plot.x + (plot.w - scale * (xr.hi - xr.lo)) / 2;
  const double y0 = plot.y + plot.h - (plot.h - scale * (yr.hi - yr.lo)) / 2;
  const Range cr = colour_range(d);
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    p.colour(viridis(colour_position(cr, d.log_scale, d.value[i])));
    cairo_arc(p.cr(), x0 + scale * (d.x[i] - xr.lo), y0 - scale * (d.y[i] - yr.lo),
              scale * d.radius[i], 0, 2 * std::numbers::pi);
    cairo_fill(p.cr());
  }
  // The colour bar: a strip of the map with the value's ticks beside it.
  constexpr int kSteps = 64;
  for (int k = 0; k < kSteps; ++k) {
    p.colour(viridis((k + 0.5) / kSteps));
    cairo_rectangle(p.cr(), bar.x, bar.y + bar.h * (1.0 - (k + 1.0) / kSteps), bar.w,
                    bar.h / kSteps + 0.3);
    cairo_fill(p.cr());
  }
  p.colour({0, 0, 0});
  cairo_set_line_width(p.cr(), 0.6);
  cairo_rectangle(p.cr(), bar.x, bar.y, bar.w, bar.h);
  cairo_stroke(p.cr());
  const Scale bar_scale{cr, d.log_scale, bar.y + bar.h, bar.y};
  draw_y_axis(p, bar_scale, bar, bar.x + bar.w, false, d.value_label);
  const double w = scale * (xr.hi - xr.lo), h = scale * (yr.hi - yr.lo);
  return {{xr, false, x0, x0 + w}, {yr, false, y0, y0 - h}, {x0, y0 - h, w, h}};
}

void draw_lines(Painter& p, const Panel& panel, const Scale& sx, const Scale& sy,
                const std::optional<Scale>& sr, const Box& plot) {
  cairo_save(p.cr());
  cairo_rectangle(p.cr(), plot.x, plot.y, plot.w, plot.h);
  cairo_clip(p.cr());
  for (const Marker& m : panel.markers) {
    p.colour({0.45, 0.45, 0.45});
    const double dash[] = {3.0, 2.0};
    cairo_set_dash(p.cr(), dash, 2, 0);
    p.line(sx(m.x), plot.y, sx(m.x), plot.y + plot.h, 0.7);
    cairo_set_dash(p.cr(), nullptr, 0, 0);
    p.text(m.label, sx(m.x) + 2, plot.y + kFontSize + 1);
  }
  for (std::size_t k = 0; k < panel.lines.size(); ++k) {
    const Line& l = panel.lines[k];
    const Scale& s = l.right_axis && sr ? *sr : sy;
    p.colour(kPalette[k % std::size(kPalette)]);
    const auto usable = [&](std::size_t i) {
      return std::isfinite(l.x[i]) && std::isfinite(l.y[i]) && (!sx.log || l.x[i] > 0) &&
             (!s.log || l.y[i] > 0);
    };
    if (l.points) {
      for (std::size_t i = 0; i < l.x.size(); ++i) {
        if (!usable(i)) continue;
        cairo_arc(p.cr(), sx(l.x[i]), s(l.y[i]), 2.2, 0, 2 * std::numbers::pi);
        cairo_fill(p.cr());
      }
    } else {
      cairo_set_line_width(p.cr(), 1.0);
      bool drawing = false;
      for (std::size_t i = 0; i < l.x.size(); ++i) {
        if (!usable(i)) {
          drawing = false;
          continue;
        }
        if (drawing) {
          cairo_line_to(p.cr(), sx(l.x[i]), s(l.y[i]));
        } else {
          cairo_move_to(p.cr(), sx(l.x[i]), s(l.y[i]));
        }
        drawing = true;
      }
      cairo_stroke(p.cr());
    }
    for (std::size_t i = 0; i < l.y_error.size() && i < l.x.size(); ++i) {
      if (!usable(i) || !std::isfinite(l.y_error[i])) continue;
      const double lo = l.y[i] - l.y_error[i];
      const double y_lo = s.log && lo <= 0 ? plot.y + plot.h : s(lo);
      p.line(sx(l.x[i]), y_lo, sx(l.x[i]), s(l.y[i] + l.y_error[i]), 0.8);
      p.line(sx(l.x[i]) - 2.5, y_lo, sx(l.x[i]) + 2.5, y_lo, 0.8);
      p.line(sx(l.x[i]) - 2.5, s(l.y[i] + l.y_error[i]), sx(l.x[i]) + 2.5, s(l.y[i] + l.y_error[i]),
             0.8);
    }
  }
  cairo_restore(p.cr());
  // The legend, top right inside the frame.
  double y = plot.y + kFontSize + 3;
  for (std::size_t k = 0; k < panel.lines.size(); ++k) {
    const Line& l = panel.lines[k];
    if (l.label.empty()) continue;
    const std::string text = l.label + (l.right_axis && sr ? " (right)" : "");
    const double x = plot.x + plot.w - 6 - p.text_width(text);
    p.colour(kPalette[k % std::size(kPalette)]);
    p.line(x - 16, y - 3, x - 4, y - 3, 1.5);
    p.colour({0, 0, 0});
    p.text(text, x, y);
    y += kFontSize + 3;
  }
}

void draw_panel(Painter& p, const Panel& panel, const Box& cell) {
  const bool discs = panel.discs.has_value();
  const Box plot = plot_of(panel, cell);
  p.colour({0, 0, 0});
  p.text(panel.title, cell.x + cell.w / 2, cell.y + 11, 0.5);
  if (discs) {
    const Box bar{plot.x + plot.w + 8, plot.y, 8, plot.h};
    const MapFrame map = draw_discs(p, *panel.discs, plot, bar);
    draw_x_axis(p, map.x, map.drawn, panel.x.label);
    draw_y_axis(p, map.y, map.drawn, map.drawn.x, true, panel.y.label);
    return;
  }
  Range xr, yr, rr;
  for (const Line& l : panel.lines) {
    for (std::size_t i = 0; i < l.x.size(); ++i) {
      if (!std::isfinite(l.y[i])) continue;
      xr.add(l.x[i], panel.x.log);
      const double e = i < l.y_error.size() && std::isfinite(l.y_error[i]) ? l.y_error[i] : 0;
      Range& r = l.right_axis && panel.right ? rr : yr;
      const bool log = l.right_axis && panel.right ? panel.right->log : panel.y.log;
      r.add(l.y[i] - e, log);
      r.add(l.y[i] + e, log);
    }
  }
  const Scale sx{finish(xr, panel.x, false), panel.x.log, plot.x, plot.x + plot.w};
  const Scale sy{finish(yr, panel.y, true), panel.y.log, plot.y + plot.h, plot.y};
  std::optional<Scale> sr;
  if (panel.right)
    sr = Scale{finish(rr, *panel.right, true), panel.right->log, plot.y + plot.h, plot.y};
  draw_lines(p, panel, sx, sy, sr, plot);
  p.colour({0, 0, 0});
  cairo_set_line_width(p.cr(), 0.8);
  cairo_rectangle(p.cr(), plot.x, plot.y, plot.w, plot.h);
  cairo_stroke(p.cr());
  draw_x_axis(p, sx, plot, panel.x.label);
  draw_y_axis(p, sy, plot, plot.x, true, panel.y.label);
  if (sr) draw_y_axis(p, *sr, plot, plot.x + plot.w, false, panel.right->label);
}

double chart_height(const Chart& chart) {
  const auto columns = static_cast<std::size_t>(std::max(1, chart.columns));
  const std::size_t rows = (chart.panels.size() + columns - 1) / columns;
  return kTitleHeight + static_cast<double>(std::max<std::size_t>(rows, 1)) * chart.panel_height;
}

void draw(const Chart& chart, cairo_t* cr) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  Painter p(cr);
  cairo_set_font_size(cr, kFontSize + 2);
  p.colour({0, 0, 0});
  p.text(chart.title, chart.width / 2, 15, 0.5);
  cairo_set_font_size(cr, kFontSize);
  for (std::size_t k = 0; k < chart.panels.size(); ++k) {
    draw_panel(p, chart.panels[k], cell_of(chart, k));
  }
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("drawing a figure: ") + cairo_status_to_string(status));
  }
}

}  // namespace

Rgb viridis(double t) {
  // Polynomial fit to matplotlib's viridis (Matt Zucker, shadertoy WlfXRN): within 0.02 of it,
  // lightness rising monotonically.
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  constexpr double c[7][3] = {{0.2777273272234177, 0.005407344544966578, 0.3340998053353061},
                              {0.1050930431085774, 1.404613529898575, 1.384590162594685},
                              {-0.3308618287255563, 0.214847559468213, 0.09509516302823659},
                              {-4.634230498983486, -5.799100973351585, -19.33244095627987},
                              {6.228269936347081, 14.17993336680509, 56.69055260068105},
                              {4.776384997670288, -13.74514537774601, -65.35303263337234},
                              {-5.435455855934631, 4.645852612178535, 26.3124352495832}};
  double rgb[3];
  for (int k = 0; k < 3; ++k) {
    double v = c[6][k];
    for (int i = 5; i >= 0; --i) v = v * t + c[i][k];
    rgb[k] = std::clamp(v, 0.0, 1.0);
  }
  return {rgb[0], rgb[1], rgb[2]};
}

Area plot_area(const Chart& chart, std::size_t panel) {
  return plot_of(chart.panels.at(panel), cell_of(chart, panel));
}

std::string chart_digest(const Chart& chart) {
  std::string text;
  const auto numbers = [&](const std::vector<double>& v) {
    for (const double x : v) text += fmt::format("{:a},", x);
    text += ';';
  };
  const auto axis = [&](const Axis& a) {
    text += fmt::format("{}|{}|{}|{};", a.label, a.log, a.min ? fmt::format("{:a}", *a.min) : "",
                        a.max ? fmt::format("{:a}", *a.max) : "");
  };
  text +=
      fmt::format("{}|{}|{:a}|{:a};", chart.title, chart.columns, chart.width, chart.panel_height);
  for (const Panel& p : chart.panels) {
    text += p.title + ';';
    axis(p.x);
    axis(p.y);
    if (p.right) axis(*p.right);
    for (const Line& l : p.lines) {
      text += fmt::format("{}|{}|{};", l.label, l.right_axis, l.points);
      numbers(l.x);
      numbers(l.y);
      numbers(l.y_error);
    }
    for (const Marker& m : p.markers) text += fmt::format("{:a}|{};", m.x, m.label);
    if (p.discs) {
      const Discs& d = *p.discs;
      numbers(d.x);
      numbers(d.y);
      numbers(d.radius);
      numbers(d.value);
      text += fmt::format("{}|{}|{}|{};", d.value_label, d.log_scale,
                          d.min ? fmt::format("{:a}", *d.min) : "",
                          d.max ? fmt::format("{:a}", *d.max) : "");
    }
  }
  return util::sha256_hex(text);
}

std::pair<int, int> png_size(const Chart& chart, double scale) {
  return {static_cast<int>(std::lround(chart.width * scale)),
          static_cast<int>(std::lround(chart_height(chart) * scale))};
}

std::string render_svg(const Chart& chart) {
  std::string bytes;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append_to_string, &bytes,
                                                                 chart.width, chart_height(chart));
  cairo_t* cr = cairo_create(surface);
  draw(chart, cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  cairo_surface_destroy(surface);
  check(status);
  return bytes;
}

std::string render_png(const Chart& chart, double scale) {
  const auto [w, h] = png_size(chart, scale);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, scale, scale);
  draw(chart, cr);
  const cairo_status_t status = cairo_status(cr);
  cairo_destroy(cr);
  std::string bytes;
  const cairo_status_t written =
      cairo_surface_write_to_png_stream(surface, append_to_string, &bytes);
  cairo_surface_destroy(surface);
  check(status);
  check(written);
  return bytes;
}

}  // namespace gsx::report
