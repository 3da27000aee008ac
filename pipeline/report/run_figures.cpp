#include "report/run_figures.hpp"

#include <fmt/format.h>

#include <cctype>

#include "report/svg_plot.hpp"

namespace gsx::report {

std::string file_safe(const std::string& label) {
  std::string out;
  for (char c : label) {
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
  }
  return out;
}

// The paper drives the plate by displacement control; a drive spring is a departure from it,
// said wherever its results are shown.
namespace {

std::string title_of(const std::string& what, const RunSeries& run) {
  if (run.drive_stiffness <= 0) return what + ", " + run.label;
  return what + ", " + run.label + " (spring-slider: drive spring " +
         fmt::format("{:g}", run.drive_stiffness) + " N/m, not the paper's displacement control)";
}

}  // namespace

std::vector<Figure> run_figures(const RunSeries& run) {
  const std::string name = file_safe(run.label);
  const std::string b_note = "b-bar (normalised betweenness, unordered pairs)";
  Plot friction{title_of("mu and b-bar", run),
                "time since start of shear (s)",
                "mu",
                b_note,
                {{"mu", run.time, run.mu, false}, {"b-bar", run.snapshot_time, run.b_mean, true}}};
  Plot thickness{title_of("thickness h and z-bar", run),
                 "time since start of shear (s)",
                 "h (m)",
                 "z-bar",
                 {{"h", run.time, run.thickness, false}, {"z-bar", run.time, run.z_mean, true}}};
  Plot porosity{title_of("z-bar and porosity n", run),
                "time since start of shear (s)",
                "z-bar",
                "porosity n",
                {{"z-bar", run.time, run.z_mean, false}, {"n", run.time, run.porosity, true}}};
  return {{"friction_b_" + name + ".svg", render_svg(friction)},
          {"thickness_z_" + name + ".svg", render_svg(thickness)},
          {"z_porosity_" + name + ".svg", render_svg(porosity)}};
}

std::vector<Figure> experiment_figures(const std::string& experiment,
                                       const std::vector<RunSeries>& runs) {
  std::vector<Figure> figures;
  Plot mu{"mu of every run, " + experiment, "time since start of shear (s)", "mu", "", {}};
  Plot b{"b-bar of every run, " + experiment,
         "time since start of shear (s)",
         "b-bar (normalised betweenness)",
         "",
         {}};
  for (const auto& run : runs) {
    auto own = run_figures(run);
    figures.insert(figures.end(), own.begin(), own.end());
    mu.series.push_back({run.label, run.time, run.mu, false});
    b.series.push_back({run.label, run.snapshot_time, run.b_mean, false});
  }
  figures.push_back({"mu_all_runs.svg", render_svg(mu)});
  figures.push_back({"b_mean_all_runs.svg", render_svg(b)});
  return figures;
}

}  // namespace gsx::report
