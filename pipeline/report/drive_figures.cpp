// How the claims statistics move with the drive (issue 24; docs/reproduction.md, How the
// findings change with the drive): for an experiment whose runs differ in drive velocity (the
// velocity steps continued from the reference's steady state), each statistic of the verdict
// table against the runs' inertial number, with its interval.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include "report/paper_figures.hpp"

namespace gsx::report {
namespace {

// The precursor horizon the figure shows (one of analysis.precursor_horizons' defaults).
constexpr double kHorizonMicroseconds = 100;

// The runs' top plates: its mass (kg) where a run sets it, NaN where it is its grains'.
std::vector<double> plate_groups(const QueryTable& rows) {
  std::vector<double> groups;
  for (double m : rows.numbers("plate_mass")) {
    const bool seen = std::any_of(groups.begin(), groups.end(), [&](double g) {
      return g == m || (std::isnan(g) && std::isnan(m));
    });
    if (!seen) groups.push_back(m);
  }
  return groups;
}

std::string plate_name(double mass) {
  return std::isnan(mass) ? "plate of its grains" : fmt::format("plate {:g} kg", mass);
}

// A statistic per run as points with error bars (the wider side of [lo, hi] about the value, so
// that a bar never understates the interval), one line per top plate when the runs differ in it;
// runs without the value are left out.
std::vector<Line> points(const QueryTable& rows, const std::string& label, const std::string& value,
                         const std::string& lo = "", const std::string& hi = "") {
  const std::vector<double> groups = plate_groups(rows);
  std::vector<Line> lines;
  for (double group : groups) {
    std::string name = label;
    if (groups.size() > 1) name += (name.empty() ? "" : ", ") + plate_name(group);
    Line line{name, {}, {}, {}, false, true};
    for (std::size_t i = 0; i < rows.rows(); ++i) {
      const double mass = rows.numbers("plate_mass")[i];
      if (!(mass == group || (std::isnan(mass) && std::isnan(group)))) continue;
      const double y = rows.numbers(value)[i];
      const double x = rows.numbers("inertial_number")[i];
      if (!std::isfinite(y) || !(x > 0)) continue;
      line.x.push_back(x);
      line.y.push_back(y);
      if (lo.empty()) continue;
      const double l = rows.numbers(lo)[i];
      const double h = rows.numbers(hi)[i];
      line.y_error.push_back(std::isfinite(l) && std::isfinite(h) ? std::max(y - l, h - y) : 0.0);
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

// The lines of several statistics in one panel.
std::vector<Line> together(std::initializer_list<std::vector<Line>> groups) {
  std::vector<Line> all;
  for (const auto& g : groups) all.insert(all.end(), g.begin(), g.end());
  return all;
}

Panel panel(const std::string& title, const std::string& y_axis, std::vector<Line> lines) {
  Panel p{title, Axis{"inertial number I", true}, Axis{y_axis}, {}, {}, {}, {}};
  for (Line& line : lines) {
    if (!line.x.empty()) p.lines.push_back(std::move(line));
  }
  return p;
}

}  // namespace

void drive_figures(store::Database& db, const std::string& experiment, PaperFigures& out) {
  const FigureQuery query = query_file(
      "drive_series.sql",
      {{"experiment", experiment}, {"horizon_us", fmt::format("{:g}", kHorizonMicroseconds)}});
  const QueryTable rows = run_query(db, query);
  const std::set<double> velocities(rows.numbers("shear_velocity").begin(),
                                    rows.numbers("shear_velocity").end());
  const std::string name = "drive_" + experiment;
  if (velocities.size() < 2) {
    out.not_applicable.push_back({name, "the experiment's runs share one drive velocity"});
    return;
  }
  const auto& scored = rows.numbers("major_scored");
  if (std::none_of(scored.begin(), scored.end(), [](double n) { return n > 0; })) {
    out.not_applicable.push_back({name, "no run has a major slip scored"});
    return;
  }
  std::vector<Panel> panels;
  panels.push_back(panel(
      "(a) major slips with S > 0", "fraction of major slips",
      together({points(rows, "b-bar", "b_fraction", "b_lo", "b_hi"),
                points(rows, "ln f_conn", "connected_fraction", "connected_lo", "connected_hi"),
                points(rows, "ln(l - 1)", "path_fraction", "path_lo", "path_hi"),
                points(rows, "b-bar at random stick times", "b_null")})));
  panels.push_back(panel("(b) z-bar's dip at major slips less the null's",
                         "dip of z-bar (contacts per grain)",
                         points(rows, "", "z_dip", "z_dip_lo", "z_dip_hi")));
  panels.push_back(panel("(c) b-bar's slope through stick", "change of b-bar per stick phase",
                         points(rows, "", "b_stick_slope", "b_slope_lo", "b_slope_hi")));
  panels.push_back(panel(
      fmt::format("(d) warning of a major slip within {:g} us", kHorizonMicroseconds),
      "AUC (0.5: no skill)",
      together({points(rows, "b-bar less its running median", "b_auc", "b_auc_lo", "b_auc_hi"),
                points(rows, "mu", "mu_auc")})));
  panels.push_back(panel("(e) slip duty cycle", "share of the time in slip events",
                         points(rows, "", "duty_cycle")));
  panels.push_back(
      panel("(f) major slips scored", "major slips", points(rows, "", "major_scored")));
  out.figures.push_back(
      {name,
       "The claims statistics against the drive: per run (a continued run: its continuation "
       "only, after analysis.steady_strain), the share of major slips whose b-bar, ln f_conn and "
       "ln(l - 1) rise through the slip's second half above both windows beside it (Wilson 95% "
       "bars; the null: b-bar at random stick times), z-bar's dip against the null's, b-bar's "
       "slope through the stick (bootstrap band over cycles), the precursor AUC and the share "
       "of time spent slipping, against the mean inertial number of the run's own shear. The "
       "paper's drive is I ~ 4e-6. The table: drive_series.sql.",
       {"How the findings move with the drive, " + experiment, std::move(panels), 2, 504, 170},
       {query}});
}

}  // namespace gsx::report
