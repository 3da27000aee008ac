// events: the slip statistics of a run (stages/slip_statistics.hpp) from its time series and its
// snapshots' b-bar over all shear segments: events.tsv (a row per slip event) and
// slip_statistics.tsv (one row for the run).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <optional>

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
      for (std::size_t i = 0; i < times.size(); ++i) {
        if (!s.t.empty() && times[i] <= s.t.back()) continue;  // a row repeated at a seam
        s.t.push_back(times[i]);
        s.mu.push_back(mu[i]);
        s.thickness.push_back(h[i]);
        s.z_mean.push_back(z[i]);
        s.normal_stress.push_back(sigma[i]);
      }
    } else if (input.spec.kind == dag::StageKind::analyze) {
      const auto table = util::read_tsv(input.directory / "network.tsv");
      const auto times = table.numbers("time");
      const auto values = table.numbers("b_mean");
      s.snapshot_t.insert(s.snapshot_t.end(), times.begin(), times.end());
      s.b_mean.insert(s.b_mean.end(), values.begin(), values.end());
    }
  }
  return s;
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
  const RunSlipStatistics stats = slip_statistics(read_signals(context.inputs()), options);

  std::string rows =
      util::tsv_line({"event_index", "t_start", "t_end", "mu_before", "mu_after", "mu_drop",
                      "b_mean_before", "b_mean_peak", "duration", "thickness_change",
                      "z_mean_change", "b_peak_delay", "b_spike_z", "b_spike"});
  for (std::size_t k = 0; k < stats.events.size(); ++k) {
    const SlipEventStatistics& e = stats.events[k];
    rows += util::tsv_line(
        {std::to_string(k), tsv_number(e.event.t_start), tsv_number(e.event.t_end),
         tsv_number(e.event.mu_before), tsv_number(e.event.mu_after), tsv_number(e.event.drop()),
         optional_number(e.b_mean_before), optional_number(e.b_mean_peak),
         tsv_number(e.event.duration()), tsv_number(e.thickness_change),
         tsv_number(e.z_mean_change), optional_number(e.b_peak_delay), optional_number(e.b_spike_z),
         e.b_spike ? std::to_string(int{*e.b_spike}) : ""});
  }
  const std::string run_row =
      util::tsv_line({"events", "spike_fraction", "mean_mu_drop", "b_slip_rate_r",
                      "b_slip_rate_lag", "mean_normal_stress", "mean_mu"}) +
      util::tsv_line({std::to_string(stats.events.size()), tsv_number(stats.spike_fraction),
                      optional_number(stats.mean_mu_drop), optional_number(stats.b_slip_rate_r),
                      optional_number(stats.b_slip_rate_lag), tsv_number(stats.mean_normal_stress),
                      tsv_number(stats.mean_mu)});
  spdlog::info("{} slip event(s) with a friction drop of at least {}, {:.0f}% with a b-bar spike",
               stats.events.size(), options.min_mu_drop, 100 * stats.spike_fraction);
  context.write_artifact("events.tsv", rows);
  context.add_table("slip_events", "events.tsv");
  context.write_artifact("slip_statistics.tsv", run_row);
  context.add_table("slip_statistics", "slip_statistics.tsv");
  context.report_progress(1.0, "events");
}

}  // namespace gsx::stages
