#include "report/run_figures.hpp"

#include <fmt/format.h>

#include <cctype>

namespace gsx::report {

std::string file_safe(const std::string& label) {
  std::string out;
  for (char c : label) {
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
  }
  return out;
}

std::vector<double> in_ms(const std::vector<double>& seconds) {
  std::vector<double> ms;
  ms.reserve(seconds.size());
  for (const double s : seconds) ms.push_back(1e3 * s);
  return ms;
}

namespace {

constexpr const char* kTimeLabel = "time since start of shear (ms)";

// The paper drives the plate by displacement control; a drive spring is a departure from it,
// said wherever its results are shown.
std::string title_of(const std::string& what, const RunSeries& run) {
  if (run.drive_stiffness <= 0) return what + ", " + run.label;
  return what + ", " + run.label +
         fmt::format(
             " (spring-slider: drive spring {:g} N/m, not the paper's displacement control)",
             run.drive_stiffness);
}

std::vector<double> in_mm(const std::vector<double>& metres) {
  std::vector<double> mm;
  for (const double m : metres) mm.push_back(1e3 * m);
  return mm;
}

}  // namespace

std::vector<Figure> run_figures(const RunSeries& run) {
  const auto t = in_ms(run.time);
  const auto ts = in_ms(run.snapshot_time);
  Chart chart;
  chart.title = title_of("Quick look", run);
  chart.panels.push_back(
      {"friction mu = tau / sigma and b-bar",
       {kTimeLabel},
       {"mu"},
       Axis{kBMeanLabel},
       {{"mu", t, run.mu, {}, false, false}, {"b-bar", ts, run.b_mean, {}, true, true}},
       {},
       {}});
  chart.panels.push_back({"layer thickness h and coordination number z-bar",
                          {kTimeLabel},
                          {"h (mm)"},
                          Axis{"z-bar"},
                          {{"h", t, in_mm(run.thickness), {}, false, false},
                           {"z-bar", t, run.z_mean, {}, true, false}},
                          {},
                          {}});
  chart.panels.push_back(
      {"z-bar and porosity n",
       {kTimeLabel},
       {"z-bar"},
       Axis{"porosity n"},
       {{"z-bar", t, run.z_mean, {}, false, false}, {"n", t, run.porosity, {}, true, false}},
       {},
       {}});
  return {{"quicklook_" + file_safe(run.label), std::move(chart)}};
}

std::vector<Figure> experiment_figures(const std::string& experiment,
                                       const std::vector<RunSeries>& runs) {
  std::vector<Figure> figures;
  Panel mu{"mu of every run", {kTimeLabel}, {"mu"}, {}, {}, {}, {}};
  Panel b{"b-bar of every run", {kTimeLabel}, {kBMeanLabel}, {}, {}, {}, {}};
  for (const auto& run : runs) {
    auto own = run_figures(run);
    figures.insert(figures.end(), own.begin(), own.end());
    mu.lines.push_back({run.label, in_ms(run.time), run.mu, {}, false, false});
    b.lines.push_back({run.label, in_ms(run.snapshot_time), run.b_mean, {}, false, false});
  }
  Chart all{"Quick look, every run of " + experiment, {std::move(mu), std::move(b)}, 1, 504, 190};
  figures.push_back({"quicklook_all_runs", std::move(all)});
  return figures;
}

}  // namespace gsx::report
