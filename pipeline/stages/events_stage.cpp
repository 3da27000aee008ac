// events: slip events of a run from its friction signal mu(t) over all shear segments
// (gsx::network::detect_slip_events), each with b-bar just before it and at its peak.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <gsx/network/slip_events.hpp>

#include "stages/engine_stages.hpp"
#include "util/tsv.hpp"

namespace gsx::stages {

using util::tsv_number;

void run_events_stage(StageContext& context) {
  std::vector<double> t, mu, snapshot_t, b_mean;
  for (const auto& input : context.inputs()) {
    if (input.spec.kind == dag::StageKind::shear) {
      const auto table = util::read_tsv(input.directory / "time_series.tsv");
      const auto times = table.numbers("time");
      const auto values = table.numbers("mu");
      for (std::size_t i = 0; i < times.size(); ++i) {
        if (!t.empty() && times[i] <= t.back()) continue;  // a row repeated at a segment seam
        t.push_back(times[i]);
        mu.push_back(values[i]);
      }
    } else if (input.spec.kind == dag::StageKind::analyze) {
      const auto table = util::read_tsv(input.directory / "network.tsv");
      const auto times = table.numbers("time");
      const auto values = table.numbers("b_mean");
      snapshot_t.insert(snapshot_t.end(), times.begin(), times.end());
      b_mean.insert(b_mean.end(), values.begin(), values.end());
    }
  }
  network::SlipDetectorOptions options;
  options.min_drop = context.params()["min_mu_drop"].get<double>();
  const auto events = network::detect_slip_events(t, mu, options);
  std::string rows = util::tsv_line({"event_index", "t_start", "t_end", "mu_before", "mu_after",
                                     "mu_drop", "b_mean_before", "b_mean_peak"});
  for (std::size_t e = 0; e < events.size(); ++e) {
    const auto& ev = events[e];
    std::string before, peak;
    double best = -1.0;
    for (std::size_t s = 0; s < snapshot_t.size(); ++s) {
      if (snapshot_t[s] <= ev.t_start) before = tsv_number(b_mean[s]);
      if (snapshot_t[s] >= ev.t_start && snapshot_t[s] <= ev.t_end && b_mean[s] > best) {
        best = b_mean[s];
        peak = tsv_number(best);
      }
    }
    rows += util::tsv_line({std::to_string(e), tsv_number(ev.t_start), tsv_number(ev.t_end),
                            tsv_number(ev.mu_before), tsv_number(ev.mu_after),
                            tsv_number(ev.drop()), before, peak});
  }
  spdlog::info("{} slip event(s) with a friction drop of at least {}", events.size(),
               options.min_drop);
  context.write_artifact("events.tsv", rows);
  context.add_table("slip_events", "events.tsv");
  context.report_progress(1.0, "events");
}

}  // namespace gsx::stages
