// The report's charts (report/chart.hpp): round ticks; SVG and PNG from one drawing, the PNG of
// the size asked and not blank; a map puts a grain at its place in the colour of its value.
#include "report/chart.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "report/ticks.hpp"

namespace gsx::report {
namespace {

TEST(Ticks, AreRoundAndCoverTheRange) {
  const auto t = nice_ticks(0.0, 1.0, 5);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), 1.0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 0.2);
  for (double v : nice_ticks(0.37, 0.52, 6)) {
    EXPECT_GE(v, 0.37 - 1e-12);
    EXPECT_LE(v, 0.52 + 1e-12);
  }
}

// A decoded PNG.
struct Image {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface{nullptr,
                                                                             cairo_surface_destroy};
  int width() const { return cairo_image_surface_get_width(surface.get()); }
  int height() const { return cairo_image_surface_get_height(surface.get()); }
  Rgb at(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface.get()) +
                               y * cairo_image_surface_get_stride(surface.get());
    const auto pixel = reinterpret_cast<const std::uint32_t*>(row)[x];
    return {((pixel >> 16) & 0xff) / 255.0, ((pixel >> 8) & 0xff) / 255.0, (pixel & 0xff) / 255.0};
  }
};

Image decode_png(const std::string& bytes) {
  struct Reader {
    const std::string* bytes;
    std::size_t at = 0;
  } reader{&bytes};
  auto read = [](void* closure, unsigned char* data, unsigned int length) {
    auto* r = static_cast<Reader*>(closure);
    if (r->at + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
    std::copy_n(r->bytes->data() + r->at, length, data);
    r->at += length;
    return CAIRO_STATUS_SUCCESS;
  };
  Image image;
  image.surface.reset(cairo_image_surface_create_from_png_stream(read, &reader));
  cairo_surface_flush(image.surface.get());
  return image;
}

Chart two_panel_chart() {
  Chart chart;
  chart.title = "mu & b-bar <test>";
  Panel friction{"friction", {"time (ms)"}, {"mu"}, Axis{"b-bar"}, {}, {{0.5, "slip"}}, {}};
  friction.lines.push_back({"mu", {0, 1, 2, 3}, {0.3, 0.35, 0.31, 0.36}, {}, false, false});
  friction.lines.push_back({"b-bar", {0, 1.5, 3}, {3e-3, 4e-3, 3.2e-3}, {}, true, true});
  Panel ccdf{"cCDF", {"b", true}, {"P(B > b)", true}, {}, {}, {}, {}};
  ccdf.lines.push_back({"", {1e-4, 1e-3, 1e-2}, {1, 0.1, 0.001}, {0.01, 0.01, 0.0}, false, true});
  chart.panels = {friction, ccdf};
  return chart;
}

TEST(Chart, DrawsTheSameChartAsSvgAndAsAPngOfTheAskedSize) {
  const Chart chart = two_panel_chart();
  const std::string svg = render_svg(chart);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  const Image png = decode_png(render_png(chart, 2.0));
  ASSERT_EQ(cairo_surface_status(png.surface.get()), CAIRO_STATUS_SUCCESS);
  const auto [w, h] = png_size(chart, 2.0);
  EXPECT_EQ(png.width(), w);
  EXPECT_EQ(png.height(), h);
  EXPECT_EQ(w, 1008);
  // Not blank: some pixels are dark (axes, text), some coloured (the lines).
  int dark = 0, coloured = 0;
  for (int y = 0; y < h; y += 2) {
    for (int x = 0; x < w; x += 2) {
      const Rgb c = png.at(x, y);
      if (c.r + c.g + c.b < 0.6) ++dark;
      if (std::abs(c.r - c.b) > 0.3) ++coloured;
    }
  }
  EXPECT_GT(dark, 200);
  EXPECT_GT(coloured, 20);
}

TEST(Chart, AMapPutsAGrainAtItsPlaceInTheColourOfItsValue) {
  Chart chart;
  chart.title = "b map";
  Discs grains;
  // Two grains side by side, 1 mm apart, with the lowest and the highest b.
  grains.x = {0.5e-3, 1.5e-3};
  grains.y = {0.5e-3, 0.5e-3};
  grains.radius = {0.5e-3, 0.5e-3};
  grains.value = {1e-4, 1e-2};
  grains.value_label = "b";
  grains.log_scale = true;
  chart.panels.push_back({"map", {"x (mm)"}, {"y (mm)"}, {}, {}, {}, grains});
  const double scale = 2.0;
  const Image png = decode_png(render_png(chart, scale));
  // The grains fill 2 x 1 mm, centred in the plot area at equal scale.
  const Area a = plot_area(chart, 0);
  const double mm = std::min(a.w / 2.0, a.h / 1.0);
  const double left = a.x + (a.w - 2.0 * mm) / 2.0, middle = a.y + a.h / 2.0;
  for (int k = 0; k < 2; ++k) {
    const double x = left + (0.5 + k) * mm;
    const Rgb expected = viridis(k);
    const Rgb got = png.at(static_cast<int>(x * scale), static_cast<int>(middle * scale));
    EXPECT_NEAR(got.r, expected.r, 0.02) << "grain " << k;
    EXPECT_NEAR(got.g, expected.g, 0.02) << "grain " << k;
    EXPECT_NEAR(got.b, expected.b, 0.02) << "grain " << k;
  }
}

TEST(Viridis, FollowsMatplotlibsMap) {
  // matplotlib's viridis at 0, 1/4, 1/2, 3/4 and 1; the fit is within 0.02.
  const double t[] = {0, 0.25, 0.5, 0.75, 1};
  const Rgb reference[] = {{0.267004, 0.004874, 0.329415},
                           {0.229739, 0.322361, 0.545706},
                           {0.127568, 0.566949, 0.550556},
                           {0.369214, 0.788888, 0.382914},
                           {0.993248, 0.906157, 0.143936}};
  for (int k = 0; k < 5; ++k) {
    const Rgb c = viridis(t[k]);
    EXPECT_NEAR(c.r, reference[k].r, 0.02) << t[k];
    EXPECT_NEAR(c.g, reference[k].g, 0.02) << t[k];
    EXPECT_NEAR(c.b, reference[k].b, 0.02) << t[k];
  }
  // Perceptually ordered: lightness rises along the map.
  double previous = -1;
  for (double u = 0; u <= 1.0; u += 0.1) {
    const Rgb c = viridis(u);
    const double luma = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    EXPECT_GT(luma, previous) << u;
    previous = luma;
  }
}

}  // namespace
}  // namespace gsx::report
