// Fig. 7a-b (the aspect-ratio samples I-IV) and the slip statistics against confinement.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "report/paper_figures.hpp"
#include "report/run_figures.hpp"

namespace gsx::report {
namespace {

// I, II, III, IV as 1-4; other labels after them in their order.
double sample_position(const std::string& label, const std::vector<std::string>& all) {
  static const std::map<std::string, double> roman{{"I", 1}, {"II", 2}, {"III", 3}, {"IV", 4}};
  if (const auto it = roman.find(label); it != roman.end()) return it->second;
  return 5.0 + static_cast<double>(std::find(all.begin(), all.end(), label) - all.begin());
}

// The index of `protocol`'s line in both panels, adding a line of points to each the first time.
std::size_t line_of_protocol(const std::string& protocol, Panel& first, Panel& second,
                             std::map<std::string, std::size_t>& lines) {
  const auto [it, added] = lines.emplace(protocol, first.lines.size());
  if (added) {
    first.lines.push_back({protocol, {}, {}, {}, false, true});
    second.lines.push_back({protocol, {}, {}, {}, false, true});
  }
  return it->second;
}

void fig7a(store::Database& db, const std::string& experiment, const ReportOptions& options,
           PaperFigures& out) {
  const FigureQuery query = query_file(
      "fig7a_aspect_ratio_means.sql",
      {{"experiment", experiment}, {"after_strain", fmt::format("{:g}", options.after_strain)}});
  const QueryTable rows = run_query(db, query);
  if (rows.rows() == 0) {
    out.missing.push_back({"fig7a", fmt::format("no stick snapshot of a sample after shear strain "
                                                "{:g}",
                                                options.after_strain)});
    return;
  }
  const std::vector<std::string>& labels = rows.texts("sample_label");
  const std::string axis = "sample (I-IV as 1-4: lx / ly falling)";
  Panel b{"(a) b-bar over the stick phases", {axis}, {kBMeanLabel}, {}, {}, {}, {}};
  Panel z{"(b) z-bar over the stick phases", {axis}, {"z-bar"}, {}, {}, {}, {}};
  std::map<std::string, std::size_t> line_of;
  for (std::size_t i = 0; i < rows.rows(); ++i) {
    const std::size_t k = line_of_protocol(rows.texts("protocol")[i], b, z, line_of);
    const double x = sample_position(labels[i], labels);
    b.lines[k].x.push_back(x);
    b.lines[k].y.push_back(rows.numbers("b_mean")[i]);
    b.lines[k].y_error.push_back(rows.numbers("b_mean_sd")[i]);
    z.lines[k].x.push_back(x);
    z.lines[k].y.push_back(rows.numbers("z_mean")[i]);
    z.lines[k].y_error.push_back(rows.numbers("z_mean_sd")[i]);
  }
  for (Panel* p : {&b, &z}) {
    p->x.min = 0.5;
    p->x.max = 4.5;
  }
  out.figures.push_back(
      {"fig7a",
       fmt::format("Fig. 7a: means over the stick snapshots after shear strain {:g}, error bars "
                   "one standard deviation over them.",
                   options.after_strain),
       {"Fig. 7a: b-bar and z-bar per sample, " + experiment, {b, z}, 2, 504, 220},
       {query}});
}

// Four snapshots of one stick phase (the longest after the transient), as the paper picks them.
std::vector<std::size_t> four_in_a_stick(const QueryTable& snapshots, const QueryTable& events,
                                         const RunInfo& run, double after_strain) {
  std::vector<double> bounds{-INFINITY};
  for (std::size_t e = 0; e < events.rows(); ++e) {
    bounds.push_back(events.numbers("t_end")[e]);
    bounds.push_back(events.numbers("t_start")[e]);
  }
  bounds.push_back(INFINITY);
  std::vector<std::size_t> best;
  for (std::size_t k = 0; k + 1 < bounds.size();
       k += 2) {  // stick k/2: (end of one, start of next)
    std::vector<std::size_t> inside;
    for (std::size_t i = 0; i < snapshots.rows(); ++i) {
      const double t = snapshots.numbers("time")[i];
      if (t > bounds[k] && t < bounds[k + 1] &&
          snapshots.numbers("shear_displacement")[i] >= after_strain * run.ly) {
        inside.push_back(i);
      }
    }
    if (inside.size() > best.size()) best = inside;
  }
  if (best.size() < 4) return best;
  std::vector<std::size_t> four;
  for (int q = 0; q < 4; ++q) four.push_back(best[(best.size() - 1) * q / 3]);
  return four;
}

void fig7b(store::Database& db, const std::string& experiment, const std::vector<RunInfo>& runs,
           const ReportOptions& options, PaperFigures& out) {
  const bool pressure = std::any_of(runs.begin(), runs.end(), [](const RunInfo& r) {
    return r.protocol == "constant_pressure" && !r.sample.empty();
  });
  Chart chart{"Fig. 7b: cCDF of b at four points of a stick phase, " + experiment, {}, 2, 504, 190};
  std::vector<FigureQuery> queries;
  std::vector<const RunInfo*> samples;
  for (const RunInfo& r : runs) {
    if (!r.sample.empty() && (!pressure || r.protocol == "constant_pressure"))
      samples.push_back(&r);
  }
  std::sort(samples.begin(), samples.end(),
            [](const RunInfo* a, const RunInfo* b) { return a->sample < b->sample; });
  for (const RunInfo* run : samples) {
    const std::map<std::string, std::string> params{{"experiment", experiment},
                                                    {"run", run->label}};
    const FigureQuery snapshots_query{
        "cCDF of b per snapshot of a run",
        "SELECT snapshot, time, shear_displacement, b_ccdf_json FROM run_network\n"
        " WHERE experiment = :experiment AND run_label = :run ORDER BY snapshot;",
        params};
    const FigureQuery events_query{
        "slip events of a run",
        "SELECT t_start, t_end FROM run_slip_events\n"
        " WHERE experiment = :experiment AND run_label = :run ORDER BY t_start;",
        params};
    const QueryTable snapshots = run_query(db, snapshots_query);
    const QueryTable events = run_query(db, events_query);
    const auto picked = four_in_a_stick(snapshots, events, *run, options.after_strain);
    if (picked.size() < 4) {
      out.missing.push_back({"fig7b", fmt::format("sample {}: {} snapshot(s) in its longest stick "
                                                  "phase, 4 needed",
                                                  run->sample, picked.size())});
      continue;
    }
    Panel p{fmt::format("sample {}", run->sample),
            {"b (normalised)", true},
            {"P(B > b)", true},
            {},
            {},
            {},
            {}};
    for (const std::size_t i : picked) {
      Line l{fmt::format("t = {:.2f} ms", 1e3 * snapshots.numbers("time")[i]),
             {},
             {},
             {},
             false,
             false};
      for (const auto& point : nlohmann::json::parse(snapshots.texts("b_ccdf_json")[i])) {
        l.x.push_back(point.at(0).get<double>());
        l.y.push_back(point.at(1).get<double>());
      }
      p.lines.push_back(std::move(l));
    }
    chart.panels.push_back(std::move(p));
    queries.push_back(snapshots_query);
    queries.push_back(events_query);
  }
  if (samples.empty()) {
    out.not_applicable.push_back({"fig7b", "the experiment has no samples I-IV"});
  } else if (!chart.panels.empty()) {
    out.figures.push_back({"fig7b",
                           "Fig. 7b: complementary CDF of particle betweenness at four snapshots "
                           "evenly spread over the longest stick phase after the transient.",
                           std::move(chart), queries});
  }
}

// Mean friction drop and b-bar spike per run against the normal stress it carried.
void slip_statistics(store::Database& db, const std::string& experiment, PaperFigures& out) {
  const FigureQuery query = query_file("slip_statistics.sql", {{"experiment", experiment}});
  const QueryTable rows = run_query(db, query);
  Panel drop{"(a) mean friction drop",
             {"normal stress carried (MPa)", true},
             {"mean drop of mu"},
             {},
             {},
             {},
             {}};
  Panel spike{"(b) mean rise of b-bar at slip",
              {"normal stress carried (MPa)", true},
              {"b-bar peak - b-bar before"},
              {},
              {},
              {},
              {}};
  std::map<std::string, std::size_t> line_of;
  for (std::size_t i = 0; i < rows.rows(); ++i) {
    if (!(rows.numbers("events")[i] > 0)) continue;
    const std::size_t k = line_of_protocol(rows.texts("protocol")[i], drop, spike, line_of);
    const double mpa = rows.numbers("carried_mpa")[i];
    drop.lines[k].x.push_back(mpa);
    drop.lines[k].y.push_back(rows.numbers("mean_mu_drop")[i]);
    spike.lines[k].x.push_back(mpa);
    spike.lines[k].y.push_back(rows.numbers("mean_b_spike")[i]);
  }
  if (drop.lines.empty()) {
    out.not_applicable.push_back({"slip_statistics", "no run has slip events"});
    return;
  }
  out.figures.push_back(
      {"slip_statistics",
       "Slip statistics: per run, the mean friction drop and the mean rise of "
       "b-bar from before a slip to its peak, against the normal stress the run "
       "carried.",
       {"Slip statistics against confinement, " + experiment, {drop, spike}, 2, 504, 220},
       {query}});
}

}  // namespace

void sample_figures(store::Database& db, const std::string& experiment,
                    const std::vector<RunInfo>& runs, const ReportOptions& options,
                    PaperFigures& out) {
  const bool samples =
      std::any_of(runs.begin(), runs.end(), [](const RunInfo& r) { return !r.sample.empty(); });
  if (samples) {
    fig7a(db, experiment, options, out);
  } else {
    out.not_applicable.push_back({"fig7a", "the experiment has no samples I-IV"});
  }
  fig7b(db, experiment, runs, options, out);
  slip_statistics(db, experiment, out);
}

}  // namespace gsx::report
