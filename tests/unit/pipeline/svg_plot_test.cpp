#include "report/svg_plot.hpp"

#include <gtest/gtest.h>

namespace gsx::report {
namespace {

TEST(SvgPlot, TicksAreRoundAndCoverTheRange) {
  const auto t = nice_ticks(0.0, 1.0, 5);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), 1.0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 0.2);
  const auto u = nice_ticks(0.37, 0.52, 6);
  for (double v : u) {
    EXPECT_GE(v, 0.37 - 1e-12);
    EXPECT_LE(v, 0.52 + 1e-12);
  }
}

TEST(SvgPlot, DrawsEverySeriesWithEscapedLabels) {
  Plot p{"mu & b",
         "t (s)",
         "mu",
         "b",
         {{"a<b", {0, 1, 2}, {1, 2, 3}, false}, {"b", {0, 1}, {5, 6}, true}}};
  const std::string svg = render_svg(p);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("mu &amp; b"), std::string::npos);
  EXPECT_NE(svg.find("a&lt;b"), std::string::npos);
  std::size_t lines = 0;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos;
       at = svg.find("<polyline", at + 1))
    ++lines;
  EXPECT_EQ(lines, 2u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace gsx::report
