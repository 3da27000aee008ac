// The claims statistics of each run (issue 23; docs/reproduction.md): the stacked profiles of
// b-bar, its parts, z-bar, h and mu around the major slips and the microslips, against time in
// units of each slip's duration, with bootstrap bands; and the ROC curves of b-bar's precursor
// scores beside the baselines, one panel per horizon.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "report/paper_figures.hpp"
#include "report/run_figures.hpp"

namespace gsx::report {
namespace {

std::map<std::string, std::string> of_run(const std::string& experiment, const RunInfo& run) {
  return {{"experiment", experiment}, {"run", run.label}};
}

// The signals of the stacked profiles, each with its panel's axis.
struct ProfileSignal {
  const char* signal;
  const char* axis;
};
constexpr ProfileSignal kProfileSignals[] = {{"b_mean", "b-bar - b-bar(W-)"},
                                             {"ln_path", "ln(l - 1) - its W- mean"},
                                             {"ln_connected", "ln f_conn - its W- mean"},
                                             {"z_mean", "z-bar - z-bar(W-)"},
                                             {"thickness", "h - h(W-) (m)"},
                                             {"mu", "mu - mu(W-)"}};

void epoch_profiles(store::Database& db, const std::string& experiment, const RunInfo& run,
                    PaperFigures& out) {
  auto params = of_run(experiment, run);
  params["alignment"] = "normalised";
  const FigureQuery query = query_file("claims_epoch_profiles.sql", params);
  const QueryTable rows = run_query(db, query);
  const std::string name = "epochs_" + file_safe(run.label);
  if (rows.rows() == 0) {
    out.not_applicable.push_back({name, "run " + run.label + " has no epoch statistics"});
    return;
  }
  std::vector<Panel> panels;
  for (const ProfileSignal& p : kProfileSignals) {
    Panel panel{fmt::format("({}) {}", static_cast<char>('a' + panels.size()), p.signal),
                {"(t - t_start) / slip duration"},
                {p.axis},
                {},
                {},
                {{0.0, "start"}, {1.0, "end"}},
                {}};
    for (const char* cls : {"major", "micro"}) {
      Line line{cls, {}, {}, {}, false, false};
      for (std::size_t i = 0; i < rows.rows(); ++i) {
        if (rows.texts("signal")[i] != p.signal || rows.texts("event_class")[i] != cls) continue;
        const double mean = rows.numbers("mean")[i];
        if (!std::isfinite(mean)) continue;
        line.x.push_back(rows.numbers("center")[i]);
        line.y.push_back(mean);
        // The wider side of the bootstrap band, so that a bar never understates it.
        const double lo = rows.numbers("lo")[i];
        const double hi = rows.numbers("hi")[i];
        line.y_error.push_back(
            std::isfinite(lo) && std::isfinite(hi) ? std::max(mean - lo, hi - mean) : 0.0);
      }
      if (!line.x.empty()) panel.lines.push_back(std::move(line));
    }
    if (!panel.lines.empty()) panels.push_back(std::move(panel));
  }
  out.figures.push_back(
      {name,
       "Superposed epochs: each signal less its mean in the window W- before the slip, averaged "
       "over the major slips (drop >= analysis.major_mu_drop) and the microslips (< "
       "micro_mu_drop) against time in units of each slip's duration (0: mu's peak, 1: its "
       "trough); bars: the bootstrap 95% band over events (its wider side). ln(l - 1) and "
       "ln f_conn are b-bar's parts: ln b-bar = ln f_conn + ln(l - 1) - ln(N - 2).",
       {"Stacked slips, " + run_title(run), std::move(panels), 2, 504, 170},
       {query}});
}

void roc_curves(store::Database& db, const std::string& experiment, const RunInfo& run,
                PaperFigures& out) {
  const FigureQuery roc_query{
      "ROC curves of a run",
      "SELECT score, horizon, false_positive_rate, true_positive_rate FROM run_precursor_roc\n"
      " WHERE experiment = :experiment AND run_label = :run ORDER BY score, horizon, point;",
      of_run(experiment, run)};
  const FigureQuery skill_query = query_file("claims_precursor.sql", of_run(experiment, run));
  const QueryTable roc = run_query(db, roc_query);
  const QueryTable skill = run_query(db, skill_query);
  const std::string name = "roc_" + file_safe(run.label);
  if (roc.rows() == 0) {
    out.not_applicable.push_back({name, "run " + run.label + " has no major slip to warn of"});
    return;
  }
  std::map<double, Panel> by_horizon;
  for (std::size_t i = 0; i < roc.rows(); ++i) {
    const double horizon_us = std::round(1e6 * roc.numbers("horizon")[i]);
    auto [it, added] = by_horizon.try_emplace(horizon_us);
    Panel& panel = it->second;
    if (added) {
      panel.title = fmt::format("major slip within {:g} us", horizon_us);
      panel.x = Axis{"false-alarm rate (share of stick time)"};
      panel.y = Axis{"hit rate"};
      panel.x.min = panel.y.min = 0.0;
      panel.x.max = panel.y.max = 1.0;
      panel.lines.push_back({"", {0.0, 1.0}, {0.0, 1.0}, {}, false, false});  // no skill
    }
    const std::string& score = roc.texts("score")[i];
    if (panel.lines.back().label.rfind(score, 0) != 0) {
      std::string label = score;
      for (std::size_t k = 0; k < skill.rows(); ++k) {
        if (skill.texts("score")[k] == score && skill.numbers("horizon_us")[k] == horizon_us) {
          label += fmt::format(" (AUC {:.2f})", skill.numbers("auc")[k]);
        }
      }
      panel.lines.push_back({label, {}, {}, {}, false, false});
    }
    panel.lines.back().x.push_back(roc.numbers("false_positive_rate")[i]);
    panel.lines.back().y.push_back(roc.numbers("true_positive_rate")[i]);
  }
  std::vector<Panel> panels;
  for (auto& [horizon, panel] : by_horizon) panels.push_back(std::move(panel));
  out.figures.push_back(
      {name,
       "b-bar as a warning of a major slip: ROC curves of the precursor scores (b-bar less its "
       "running median, its slope, ln(l - 1)) and of the baselines (mu, h, time since the last "
       "slip), from stick samples only, each weighted by the stick time it stands for; the "
       "diagonal is no skill. AUC intervals and the gain over mu: the table of "
       "claims_precursor.sql.",
       {"Precursor skill, " + run_title(run), std::move(panels), 2, 504, 200},
       {skill_query, roc_query}});
}

}  // namespace

void claims_figures(store::Database& db, const std::string& experiment,
                    const std::vector<RunInfo>& runs, PaperFigures& out) {
  for (const RunInfo& run : runs) {
    epoch_profiles(db, experiment, run, out);
    roc_curves(db, experiment, run, out);
  }
}

}  // namespace gsx::report
