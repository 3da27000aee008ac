#pragma once
// The figures of a run, as in the paper: mu and b-bar against time (fig. 2a, 3), thickness h and
// z-bar (fig. 2b), z-bar and porosity (fig. 4); and mu of all runs together.
#include <string>
#include <utility>
#include <vector>

namespace gsx::report {

struct RunSeries {
  std::string label;
  double drive_stiffness = 0;  // N/m; > 0: a spring-slider, named in the figures' titles
  std::vector<double> time, mu, thickness, porosity, z_mean;   // time series
  std::vector<double> snapshot_time, b_mean, snapshot_z_mean;  // network measures
};

struct Figure {
  std::string file_name;  // e.g. "friction_b_base.svg"
  std::string svg;
};

std::vector<Figure> run_figures(const RunSeries& run);
std::vector<Figure> experiment_figures(const std::string& experiment,
                                       const std::vector<RunSeries>& runs);
// A run label as a file name part: letters, digits, '-', '.', others replaced by '_'.
std::string file_safe(const std::string& label);

}  // namespace gsx::report
