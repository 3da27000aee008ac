#include "stages/claims_tables.hpp"

#include <cmath>

#include "util/tsv.hpp"

namespace gsx::stages {
namespace {

// Empty (NULL in the table) where a statistic is not defined.
std::string number(double value) {
  return std::isfinite(value) ? util::tsv_number(value) : "";
}
std::string count(std::size_t value) {
  return std::to_string(value);
}

}  // namespace

std::string slip_event_scores_tsv(const ClaimsStatistics& claims) {
  std::string text =
      util::tsv_line({"event_index", "signal", "s", "s_scaled", "step", "dip", "recovery"});
  for (const ClassEpochs& epochs : claims.epochs) {
    if (epochs.event_class != "all") continue;
    for (std::size_t i = 0; i < epochs.events.size(); ++i) {
      const network::EventScore& e = epochs.result.scores[i];
      if (!e.scored) continue;
      text +=
          util::tsv_line({count(epochs.events[i]), epochs.signal, number(e.s), number(e.s_scaled),
                          number(e.step), number(e.dip), number(e.recovery)});
    }
  }
  return text;
}

std::string epoch_statistics_tsv(const ClaimsStatistics& claims) {
  std::string text = util::tsv_line(
      {"event_class",   "signal",      "events",      "scored",        "positive",
       "fraction",      "fraction_lo", "fraction_hi", "null_scored",   "null_positive",
       "null_fraction", "null_lo",     "null_hi",     "noise",         "mean_s_scaled",
       "s_scaled_lo",   "s_scaled_hi", "mean_step",   "step_lo",       "step_hi",
       "mean_dip",      "dip_lo",      "dip_hi",      "null_mean_dip", "mean_recovery"});
  for (const ClassEpochs& epochs : claims.epochs) {
    const network::EpochResult& r = epochs.result;
    text += util::tsv_line({epochs.event_class,
                            epochs.signal,
                            count(epochs.events.size()),
                            count(r.positive.trials),
                            count(r.positive.successes),
                            number(r.positive.fraction),
                            number(r.positive.lo),
                            number(r.positive.hi),
                            count(r.null_positive.trials),
                            count(r.null_positive.successes),
                            number(r.null_positive.fraction),
                            number(r.null_positive.lo),
                            number(r.null_positive.hi),
                            number(r.noise),
                            number(r.mean_s_scaled),
                            number(r.mean_s_scaled_band.lo),
                            number(r.mean_s_scaled_band.hi),
                            number(r.mean_step),
                            number(r.mean_step_band.lo),
                            number(r.mean_step_band.hi),
                            number(r.mean_dip),
                            number(r.mean_dip_band.lo),
                            number(r.mean_dip_band.hi),
                            number(r.null_mean_dip),
                            number(r.mean_recovery)});
  }
  return text;
}

std::string epoch_profiles_tsv(const ClaimsStatistics& claims) {
  std::string text = util::tsv_line(
      {"event_class", "signal", "alignment", "bin", "center", "mean", "lo", "hi", "events"});
  for (const ClassEpochs& epochs : claims.epochs) {
    const auto rows = [&](const std::vector<network::ProfilePoint>& points, const char* alignment) {
      for (std::size_t k = 0; k < points.size(); ++k) {
        const network::ProfilePoint& p = points[k];
        text += util::tsv_line({epochs.event_class, epochs.signal, alignment, count(k),
                                util::tsv_number(p.center), number(p.mean), number(p.lo),
                                number(p.hi), count(p.events)});
      }
    };
    rows(epochs.result.by_time, "time");
    rows(epochs.result.by_normalised, "normalised");
  }
  return text;
}

std::string stick_trends_tsv(const ClaimsStatistics& claims) {
  std::string text =
      util::tsv_line({"signal", "sticks", "samples", "mean", "slope", "slope_lo", "slope_hi"});
  for (const StickTrendRow& row : claims.trends) {
    const network::StickTrend& t = row.trend;
    text += util::tsv_line({row.signal, count(t.sticks), count(t.samples), number(t.mean),
                            number(t.slope), number(t.band.lo), number(t.band.hi)});
  }
  return text;
}

std::string precursor_skill_tsv(const ClaimsStatistics& claims) {
  std::string text =
      util::tsv_line({"score", "horizon", "positives", "negatives", "auc", "auc_lo", "auc_hi",
                      "threshold", "targets", "warned", "median_lead", "lead_q1", "lead_q3",
                      "auc_mu", "auc_with_mu", "delta_auc", "delta_lo", "delta_hi"});
  for (const PrecursorRow& row : claims.precursors) {
    for (std::size_t h = 0; h < row.skill.size(); ++h) {
      const network::HorizonSkill& k = row.skill[h];
      const bool gain = h < row.gain.size();
      const network::LogisticGain g = gain ? row.gain[h] : network::LogisticGain{};
      const auto gain_number = [&](double value) { return gain ? number(value) : ""; };
      text += util::tsv_line(
          {row.score, util::tsv_number(k.horizon), count(k.positives), count(k.negatives),
           number(k.auc), number(k.auc_band.lo), number(k.auc_band.hi), number(k.threshold),
           count(k.warned.trials), count(k.warned.successes), number(k.median_lead),
           number(k.lead_quartiles.lo), number(k.lead_quartiles.hi), gain_number(g.auc_base),
           gain_number(g.auc_combined), gain_number(g.delta), gain_number(g.delta_band.lo),
           gain_number(g.delta_band.hi)});
    }
  }
  return text;
}

std::string precursor_roc_tsv(const ClaimsStatistics& claims) {
  std::string text = util::tsv_line(
      {"score", "horizon", "point", "false_positive_rate", "true_positive_rate", "threshold"});
  for (const PrecursorRow& row : claims.precursors) {
    for (const network::HorizonSkill& k : row.skill) {
      for (std::size_t p = 0; p < k.roc.size(); ++p) {
        const network::RocPoint& point = k.roc[p];
        text +=
            util::tsv_line({row.score, util::tsv_number(k.horizon), count(p),
                            util::tsv_number(point.false_positive_rate),
                            util::tsv_number(point.true_positive_rate), number(point.threshold)});
      }
    }
  }
  return text;
}

}  // namespace gsx::stages
