// events: the slip statistics of a run (stages/slip_statistics.hpp) from its time series and its
// snapshots' measures over all shear segments: events.tsv (a row per slip event, with its class)
// and slip_statistics.tsv (one row for the run); and the claims statistics
// (stages/claims_statistics.hpp): epoch scores per event, epoch statistics and profiles per class,
// stick trends, precursor skill and ROC curves.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <optional>

#include "stages/claims_statistics.hpp"
#include "stages/claims_tables.hpp"
#include "stages/engine_stages.hpp"
#include "stages/slip_statistics.hpp"
#include "util/tsv.hpp"

namespace gsx::stages {
namespace {

using util::tsv_number;

std::string optional_number(const std::optional<double>& value) {
  return value ? tsv_number(*value) : "";
}

RunSignals read_signals(const std::vector<StageInput>& inputs) {
  RunSignals s;
  for (const auto& input : inputs) {
    // A shear segment's time series, or an imported run's (stages/import_stage.cpp).
    if (input.spec.kind == dag::StageKind::shear || input.spec.kind == dag::StageKind::import) {
      const auto table = util::read_tsv(input.directory / "time_series.tsv");
      const auto times = table.numbers("time");
      const auto mu = table.numbers("mu");
      const auto h = table.numbers("thickness");
      const auto z = table.numbers("z_mean");
      const auto sigma = table.numbers("normal_stress");
      const auto displacement = table.numbers("shear_displacement");
      for (std::size_t i = 0; i < times.size(); ++i) {
        if (!s.t.empty() && times[i] <= s.t.back()) continue;  // a row repeated at a seam
        s.t.push_back(times[i]);
        s.mu.push_back(mu[i]);
        s.thickness.push_back(h[i]);
        s.z_mean.push_back(z[i]);
        s.normal_stress.push_back(sigma[i]);
        s.shear_displacement.push_back(displacement[i]);
      }
    } else if (input.spec.kind == dag::StageKind::analyze) {
      const auto table = util::read_tsv(input.directory / "network.tsv");
      const auto times = table.numbers("time");
      const std::vector<std::pair<std::vector<double>*, std::vector<double>>> columns{
          {&s.b_mean, table.numbers("b_mean")},
          {&s.mean_path_length, table.numbers("mean_path_length")},
          {&s.connected_fraction, table.numbers("connected_fraction")},
          {&s.snapshot_z_mean, table.numbers("z_mean")},
          {&s.z_bulk, table.numbers_or_nan("z_bulk")},
          {&s.z_load_bearing, table.numbers_or_nan("z_load_bearing")},
          {&s.z_non_rattler, table.numbers("z_non_rattler")}};
      for (std::size_t i = 0; i < times.size(); ++i) {
        if (!s.snapshot_t.empty() && times[i] <= s.snapshot_t.back()) continue;  // at a seam
        s.snapshot_t.push_back(times[i]);
        for (const auto& [column, values] : columns) column->push_back(values[i]);
      }
    }
  }
  return s;
}

// The claims statistics' options: the analysis section's, and the windows of the slip snapshots.
ClaimsOptions claims_options(const nlohmann::json& analysis, const nlohmann::json& outputs) {
  ClaimsOptions o;
  o.steady_strain = analysis.at("steady_strain").get<double>();
  o.major_mu_drop = analysis.at("major_mu_drop").get<double>();
  o.micro_mu_drop = analysis.at("micro_mu_drop").get<double>();
  o.detrend_window = analysis.at("detrend_window").get<double>();
  o.slope_window = analysis.at("slope_window").get<double>();
  const auto resamples = analysis.at("bootstrap_resamples").get<std::size_t>();
  o.epoch.bootstrap = o.trend.bootstrap = o.precursor.bootstrap = resamples;
  o.precursor.horizons = analysis.at("precursor_horizons").get<std::vector<double>>();
  o.precursor.false_alarm_rate = analysis.at("false_alarm_rate").get<double>();
  // The windows beside each slip are those the recorder sampled at the slip's cadence
  // (outputs.slip_margin, at least a sample interval); without slip snapshots, two regular
  // snapshot intervals, so that each window holds a snapshot or two.
  const double slip_interval = outputs.at("slip_snapshot_interval").get<double>();
  if (slip_interval > 0) {
    o.epoch.margin = std::max(outputs.at("slip_margin").get<double>(),
                              outputs.at("sample_interval").get<double>());
    o.epoch.bin_width = std::max(8e-6, 2 * slip_interval);
  } else {
    o.epoch.bin_width = outputs.at("snapshot_interval").get<double>();
    o.epoch.margin = std::max(outputs.at("slip_margin").get<double>(), 2 * o.epoch.bin_width);
  }
  return o;
}

}  // namespace

void run_events_stage(StageContext& context) {
  const auto& analysis = context.params().at("analysis");
  SlipStatisticsOptions options;
  options.min_mu_drop = analysis.at("min_mu_drop").get<double>();
  options.spike_sigmas = analysis.at("spike_sigmas").get<double>();
  options.baseline = analysis.at("spike_baseline").get<double>();
  // At least the reach of the snapshots a slip has: those taken through it when there are
  // (outputs.slip_snapshot_interval; up to a sample interval before its peak and after its
  // trough), else the regular ones, so that its peak is always found and the spike test's
  // background is the stick's.
  const nlohmann::json& outputs = context.params().at("outputs");
  const bool slip_snapshots = outputs.at("slip_snapshot_interval").get<double>() > 0;
  options.window =
      std::max(analysis.at("peak_window").get<double>(),
               outputs.at(slip_snapshots ? "sample_interval" : "snapshot_interval").get<double>());
  const RunSignals signals = read_signals(context.inputs());
  const RunSlipStatistics stats = slip_statistics(signals, options);
  std::vector<network::SlipEvent> events;
  for (const SlipEventStatistics& e : stats.events) events.push_back(e.event);
  const ClaimsStatistics claims =
      claims_statistics(signals, events, claims_options(analysis, outputs));

  std::string rows = util::tsv_line({"event_index", "t_start", "t_end", "mu_before", "mu_after",
                                     "mu_drop", "b_mean_before", "b_mean_peak", "duration",
                                     "thickness_change", "z_mean_change", "b_peak_delay",
                                     "b_peak_robust_z", "b_peak_above_stick", "event_class"});
  for (std::size_t k = 0; k < stats.events.size(); ++k) {
    const SlipEventStatistics& e = stats.events[k];
    rows +=
        util::tsv_line({std::to_string(k), tsv_number(e.event.t_start), tsv_number(e.event.t_end),
                        tsv_number(e.event.mu_before), tsv_number(e.event.mu_after),
                        tsv_number(e.event.drop()), optional_number(e.b_mean_before),
                        optional_number(e.b_mean_peak), tsv_number(e.event.duration()),
                        tsv_number(e.thickness_change), tsv_number(e.z_mean_change),
                        optional_number(e.b_peak_delay), optional_number(e.b_peak_robust_z),
                        e.b_peak_above_stick ? std::to_string(int{*e.b_peak_above_stick}) : "",
                        claims.event_classes[k]});
  }
  const std::string run_row =
      util::tsv_line({"events", "peak_above_stick_fraction", "mean_mu_drop", "b_slip_rate_r",
                      "b_slip_rate_lag", "mean_normal_stress", "mean_mu"}) +
      util::tsv_line({std::to_string(stats.events.size()),
                      tsv_number(stats.peak_above_stick_fraction),
                      optional_number(stats.mean_mu_drop), optional_number(stats.b_slip_rate_r),
                      optional_number(stats.b_slip_rate_lag), tsv_number(stats.mean_normal_stress),
                      tsv_number(stats.mean_mu)});
  spdlog::info("{} slip event(s) with a friction drop of at least {}, {:.0f}% with a b-bar spike",
               stats.events.size(), options.min_mu_drop, 100 * stats.peak_above_stick_fraction);
  context.write_artifact("events.tsv", rows);
  context.add_table("slip_events", "events.tsv");
  context.write_artifact("slip_statistics.tsv", run_row);
  context.add_table("slip_statistics", "slip_statistics.tsv");
  const std::pair<const char*, std::string> claim_tables[] = {
      {"slip_event_scores", slip_event_scores_tsv(claims)},
      {"epoch_statistics", epoch_statistics_tsv(claims)},
      {"epoch_profiles", epoch_profiles_tsv(claims)},
      {"stick_trends", stick_trends_tsv(claims)},
      {"precursor_skill", precursor_skill_tsv(claims)},
      {"precursor_roc", precursor_roc_tsv(claims)}};
  for (const auto& [table, text] : claim_tables) {
    const std::string file = std::string(table) + ".tsv";
    context.write_artifact(file, text);
    context.add_table(table, file);
  }
  context.report_progress(1.0, "events");
}

}  // namespace gsx::stages
