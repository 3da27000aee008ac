// Figs. 2a-b, 2c-d, 3 and 4: signals against the time since the start of the shear.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "report/paper_figures.hpp"
#include "report/run_figures.hpp"

namespace gsx::report {
namespace {

constexpr const char* kTime = "time since start of shear (ms)";

struct Trace {
  std::vector<double> t, mu, ts, b, h, z, n;  // t, ts in ms; h in mm
};

std::map<std::string, std::string> of_run(const std::string& experiment, const RunInfo& run) {
  return {{"experiment", experiment}, {"run", run.label}};
}

FigureQuery porosity_query(const std::string& experiment, const RunInfo& run) {
  return {"z-bar and porosity of a run",
          "SELECT time, z_mean, porosity FROM run_time_series\n"
          " WHERE experiment = :experiment AND run_label = :run ORDER BY time;",
          of_run(experiment, run)};
}

Trace load_trace(store::Database& db, const std::vector<FigureQuery>& q) {
  Trace tr;
  const QueryTable signals = run_query(db, q[0]);
  for (std::size_t i = 0; i < signals.rows(); ++i) {
    const bool mu = signals.texts("signal")[i] == "mu";
    (mu ? tr.t : tr.ts).push_back(1e3 * signals.numbers("time")[i]);
    (mu ? tr.mu : tr.b).push_back(signals.numbers("value")[i]);
  }
  const QueryTable shape = run_query(db, q[1]);
  for (const double h : shape.numbers("thickness")) tr.h.push_back(1e3 * h);
  tr.z = shape.numbers("z_mean");
  tr.n = run_query(db, q[2]).numbers("porosity");
  return tr;
}

// The part of a trace within [from, to] ms.
void keep_between(std::vector<double>& t, std::vector<std::vector<double>*> values, double from,
                  double to) {
  std::vector<double> kept_t;
  std::vector<std::vector<double>> kept(values.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from || t[i] > to) continue;
    kept_t.push_back(t[i]);
    for (std::size_t k = 0; k < values.size(); ++k) kept[k].push_back((*values[k])[i]);
  }
  t = kept_t;
  for (std::size_t k = 0; k < values.size(); ++k) *values[k] = kept[k];
}

std::vector<Panel> friction_and_thickness(const Trace& tr) {
  Panel a{
      "(a) friction mu = tau / sigma and b-bar", {kTime}, {"mu"}, Axis{kBMeanLabel}, {}, {}, {}};
  a.lines.push_back({"mu", tr.t, tr.mu, {}, false, false});
  a.lines.push_back({"b-bar", tr.ts, tr.b, {}, true, false});
  Panel b{"(b) layer thickness h and coordination number z-bar",
          {kTime},
          {"h (mm)"},
          Axis{"z-bar"},
          {},
          {},
          {}};
  b.lines.push_back({"h", tr.t, tr.h, {}, false, false});
  b.lines.push_back({"z-bar", tr.t, tr.z, {}, true, false});
  return {a, b};
}

void fig2(store::Database& db, const std::string& experiment, const RunInfo& run,
          const ReportOptions& options, PaperFigures& out) {
  const std::vector<FigureQuery> queries{
      query_file("fig2a_friction_and_b.sql", of_run(experiment, run)),
      query_file("fig2b_thickness_and_z.sql", of_run(experiment, run)),
      porosity_query(experiment, run)};
  const Trace tr = load_trace(db, queries);
  const std::string name = file_safe(run.label);
  if (tr.t.empty()) {
    out.missing.push_back({"fig2ab_" + name, "run " + run.label + " has no time series"});
    return;
  }
  if (tr.b.empty()) {
    out.missing.push_back(
        {"fig2ab_" + name, "run " + run.label + " has no network measures (b-bar): drawn without"});
  }
  out.figures.push_back({"fig2ab_" + name,
                         "Fig. 2a-b: friction and mean betweenness, thickness and coordination "
                         "number over the whole shear.",
                         {"Fig. 2a-b, " + run_title(run), friction_and_thickness(tr), 1, 504, 200},
                         queries});
  Panel z{"(c) z-bar and porosity n (h between the plates' contact surfaces)",
          {kTime},
          {"z-bar"},
          Axis{"porosity n"},
          {},
          {},
          {}};
  z.lines.push_back({"z-bar", tr.t, tr.z, {}, false, false});
  z.lines.push_back({"n", tr.t, tr.n, {}, true, false});
  out.figures.push_back({"fig4_" + name,
                         "Fig. 4: coordination number and porosity.",
                         {"Fig. 4, " + run_title(run), {z}, 1, 504, 220},
                         {queries[2]}});

  // Fig. 2c-d: the same around one slip, its start and end marked.
  const FigureQuery events_query{
      "slip events of a run",
      "SELECT event_index, t_start, t_end, mu_drop FROM run_slip_events\n"
      " WHERE experiment = :experiment AND run_label = :run ORDER BY event_index;",
      of_run(experiment, run)};
  const QueryTable events = run_query(db, events_query);
  if (events.rows() == 0) {
    out.not_applicable.push_back({"fig2cd_" + name, "run " + run.label + " has no slip events"});
    return;
  }
  std::size_t pick = 0;
  for (std::size_t i = 0; i < events.rows(); ++i) {
    if (options.event) {
      if (events.numbers("event_index")[i] == static_cast<double>(*options.event)) pick = i;
    } else if (events.numbers("mu_drop")[i] > events.numbers("mu_drop")[pick]) {
      pick = i;
    }
  }
  if (options.event && events.numbers("event_index")[pick] != static_cast<double>(*options.event)) {
    out.missing.push_back(
        {"fig2cd_" + name, fmt::format("run {} has no slip event {} (0 to {})", run.label,
                                       *options.event, events.rows() - 1)});
    return;
  }
  const double start = 1e3 * events.numbers("t_start")[pick];
  const double end = 1e3 * events.numbers("t_end")[pick];
  const double pad = std::max(2.0 * (end - start), 0.2);
  Trace zoom = tr;
  keep_between(zoom.t, {&zoom.mu, &zoom.h, &zoom.z, &zoom.n}, start - pad, end + pad);
  keep_between(zoom.ts, {&zoom.b}, start - pad, end + pad);
  std::vector<Panel> panels = friction_and_thickness(zoom);
  panels[0].title = "(c) mu and b-bar around the slip";
  panels[1].title = "(d) h and z-bar around the slip";
  for (Panel& p : panels) {
    p.markers = {{start, "start"}, {end, "end"}};
    for (Line& l : p.lines) l.points = l.label == "b-bar";
  }
  out.figures.push_back(
      {"fig2cd_" + name,
       fmt::format("Fig. 2c-d: slip event {} (drop of mu {:.3f}, {:.0f} us), {} b-bar values "
                   "inside it.",
                   static_cast<long>(events.numbers("event_index")[pick]),
                   events.numbers("mu_drop")[pick], 1e3 * (end - start),
                   std::count_if(zoom.ts.begin(), zoom.ts.end(),
                                 [&](double t) { return t >= start && t <= end; })),
       {fmt::format("Fig. 2c-d, {}: slip event {}", run_title(run),
                    static_cast<long>(events.numbers("event_index")[pick])),
        panels, 1, 504, 200},
       {queries[0], queries[1], events_query}});
}

// Fig. 3: mu and b-bar per confining stress, stacked on one time axis.
void fig3(store::Database& db, const std::string& experiment, const std::vector<RunInfo>& runs,
          PaperFigures& out) {
  std::map<double, const RunInfo*> by_stress;
  for (const RunInfo& r : runs) by_stress.emplace(r.confining_stress, &r);
  if (by_stress.size() < 2) {
    out.not_applicable.push_back({"fig3", "the experiment has one confining stress"});
    return;
  }
  const FigureQuery query =
      query_file("fig3_confinement_friction_and_b.sql", {{"experiment", experiment}});
  const QueryTable rows = run_query(db, query);
  std::map<double, Panel> panels;
  double t_min = INFINITY, t_max = -INFINITY;
  for (std::size_t i = 0; i < rows.rows(); ++i) {
    const double mpa = rows.numbers("confining_stress_mpa")[i];
    Panel& p = panels[mpa];
    if (p.lines.empty()) {
      p = {fmt::format("sigma = {:g} MPa", mpa), {kTime}, {"mu"}, Axis{kBMeanLabel}, {}, {}, {}};
      p.lines.push_back({"mu", {}, {}, {}, false, false});
      p.lines.push_back({"b-bar", {}, {}, {}, true, false});
    }
    const double t = 1e3 * rows.numbers("time")[i];
    t_min = std::min(t_min, t);
    t_max = std::max(t_max, t);
    p.lines[0].x.push_back(t);
    p.lines[0].y.push_back(rows.numbers("mu")[i]);
    if (std::isfinite(rows.numbers("b_mean")[i])) {
      p.lines[1].x.push_back(t);
      p.lines[1].y.push_back(rows.numbers("b_mean")[i]);
    }
  }
  Chart chart{"Fig. 3: friction and b-bar per confining stress, " + experiment, {}, 1, 504, 170};
  for (auto& [mpa, p] : panels) {
    p.x.min = t_min;
    p.x.max = t_max;
    chart.panels.push_back(p);
  }
  if (chart.panels.size() < by_stress.size()) {
    out.missing.push_back({"fig3", fmt::format("{} of {} confining stresses have a time series",
                                               chart.panels.size(), by_stress.size())});
  }
  out.figures.push_back({"fig3",
                         "Fig. 3: mu and b-bar at each confining stress (b-bar at the "
                         "snapshots that fall on a sample of mu).",
                         std::move(chart),
                         {query}});
}

}  // namespace

void time_figures(store::Database& db, const std::string& experiment,
                  const std::vector<RunInfo>& runs, const ReportOptions& options,
                  PaperFigures& out) {
  for (const RunInfo& run : runs) fig2(db, experiment, run, options, out);
  fig3(db, experiment, runs, out);
}

}  // namespace gsx::report
