#pragma once
// The quick-look figures the report stage draws at the end of `gsx run`, from the stages' files:
// per run mu and b-bar, h and z-bar, z-bar and porosity against time (the paper's figs. 2a-b and
// 4); mu and b-bar of all runs together. `gsx report` draws the paper's figures from the
// database (report/paper_figures.hpp).
#include <string>
#include <vector>

#include "report/chart.hpp"

namespace gsx::report {

struct RunSeries {
  std::string label;
  double drive_stiffness = 0;  // N/m; > 0: a spring-slider, named in the figures' titles
  std::vector<double> time, mu, thickness, porosity, z_mean;   // time series
  std::vector<double> snapshot_time, b_mean, snapshot_z_mean;  // network measures
};

struct Figure {
  std::string name;  // the files' name without extension: <name>.svg, <name>.png
  Chart chart;
};

std::vector<Figure> run_figures(const RunSeries& run);
std::vector<Figure> experiment_figures(const std::string& experiment,
                                       const std::vector<RunSeries>& runs);
// A run label as a file name part: letters, digits, '-', '.', others replaced by '_'.
std::string file_safe(const std::string& label);
// Seconds to milliseconds, for time axes.
std::vector<double> in_ms(const std::vector<double>& seconds);

// The normalisation of b, said on every axis that shows it (docs/design.md).
inline constexpr const char* kBMeanLabel = "b-bar (per (N-1)(N-2)/2 pairs)";

}  // namespace gsx::report
