#include "report/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace gsx::report {
namespace {

constexpr std::array<const char*, 8> kColours{"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                              "#9467bd", "#8c564b", "#e377c2", "#17becf"};
constexpr double kLeft = 80, kRight = 80, kTop = 40, kBottom = 55;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void settle() {
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (hi - lo <= 1e-300 + 1e-12 * std::abs(hi)) {
      const double pad = std::abs(hi) > 0 ? 0.05 * std::abs(hi) : 1.0;
      lo -= pad;
      hi += pad;
    }
  }
};

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      out += "&amp;";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
  const double raw = (hi - lo) / std::max(1, count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) {
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return ticks;
}

std::string render_svg(const Plot& plot) {
  Range x, left, right;
  for (const auto& s : plot.series) {
    for (double v : s.x) x.add(v);
    for (double v : s.y) (s.right_axis ? right : left).add(v);
  }
  x.settle();
  left.settle();
  right.settle();
  const double w = plot.width - kLeft - kRight, h = plot.height - kTop - kBottom;
  auto px = [&](double v) { return kLeft + (v - x.lo) / (x.hi - x.lo) * w; };
  auto py = [&](double v, const Range& r) { return kTop + h - (v - r.lo) / (r.hi - r.lo) * h; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n<text x=\"{}\" y=\"22\" text-anchor=\"middle\" "
      "font-size=\"14\">{}</text>\n",
      plot.width, plot.height, plot.width / 2, escape(plot.title));
  svg += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
      "stroke=\"black\"/>\n",
      kLeft, kTop, w, h);
  for (double t : nice_ticks(x.lo, x.hi, 8)) {
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"black\"/>"
        "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4:.4g}</text>\n",
        px(t), kTop + h, kTop + h + 5, kTop + h + 18, t);
  }
  for (double t : nice_ticks(left.lo, left.hi, 6)) {
    svg += fmt::format(
        "<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"black\"/>"
        "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:.4g}</text>\n",
        kLeft - 5, kLeft, py(t, left), kLeft - 8, py(t, left) + 4, t);
  }
  const bool has_right = !plot.right_label.empty();
  if (has_right) {
    for (double t : nice_ticks(right.lo, right.hi, 6)) {
      svg += fmt::format(
          "<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.1f}\" y2=\"{2:.1f}\" stroke=\"black\"/>"
          "<text x=\"{3}\" y=\"{4:.1f}\">{5:.4g}</text>\n",
          kLeft + w, kLeft + w + 5, py(t, right), kLeft + w + 8, py(t, right) + 4, t);
    }
  }
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", kLeft + w / 2,
                     plot.height - 12, escape(plot.x_label));
  svg += fmt::format(
      "<text transform=\"translate(18,{}) rotate(-90)\" text-anchor=\"middle\">{}"
      "</text>\n",
      kTop + h / 2, escape(plot.y_label));
  if (has_right) {
    svg += fmt::format(
        "<text transform=\"translate({},{}) rotate(90)\" text-anchor=\"middle\">{}"
        "</text>\n",
        plot.width - 14, kTop + h / 2, escape(plot.right_label));
  }
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const auto& s = plot.series[k];
    const Range& r = s.right_axis ? right : left;
    std::string points;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      points += fmt::format("{:.1f},{:.1f} ", px(s.x[i]), py(s.y[i], r));
    }
    const char* colour = kColours[k % kColours.size()];
    svg += fmt::format(
        "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.2\"{} points=\"{}\"/>\n", colour,
        s.right_axis ? " stroke-dasharray=\"5,3\"" : "", points);
    svg += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"{}\">{}{}</text>\n", kLeft + 10,
                       kTop + 16 + 15 * static_cast<double>(k), colour, escape(s.label),
                       s.right_axis ? " (right axis)" : "");
  }
  return svg + "</svg>\n";
}

}  // namespace gsx::report
