#include "report/paper_figures.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace gsx::report {

std::vector<RunInfo> experiment_runs(store::Database& db, const std::string& experiment) {
  // The newest recording of the experiment (a name may have been run with other contents).
  auto rows = db.prepare(
      "SELECT r.run_id, r.run_label, coalesce(r.sample_label, ''), r.protocol, "
      "r.confining_stress, coalesce(json_extract(r.config_json, '$.shear.drive_stiffness'), 0), "
      "r.lx, r.ly, r.lz FROM runs r JOIN experiments e USING (experiment_id) "
      "WHERE e.name = ? AND e.last_run_at = (SELECT max(last_run_at) FROM experiments "
      "WHERE name = e.name) ORDER BY r.run_id");
  rows.bind(1, experiment);
  std::vector<RunInfo> runs;
  while (rows.step()) {
    runs.push_back({rows.column_int(0), rows.column_text(1), rows.column_text(2),
                    rows.column_text(3), rows.column_double(4), rows.column_double(5),
                    rows.column_double(6), rows.column_double(7), rows.column_double(8)});
  }
  // The samples I-IV of the paper are boxes of other shapes; a series that keeps the box (the
  // drive velocities of a velocity-step series) has no samples for figs. 6 and 7.
  const bool one_box = std::all_of(runs.begin(), runs.end(), [&](const RunInfo& r) {
    return r.lx == runs.front().lx && r.ly == runs.front().ly && r.lz == runs.front().lz;
  });
  if (one_box) {
    for (RunInfo& r : runs) r.sample.clear();
  }
  return runs;
}

std::string run_title(const RunInfo& run) {
  if (run.drive_stiffness <= 0) return run.label;
  return fmt::format(
      "{} (spring-slider: drive spring {:g} N/m, not the paper's displacement "
      "control)",
      run.label, run.drive_stiffness);
}

PaperFigures paper_figures(store::Database& db, const std::string& experiment,
                           const std::filesystem::path& workdir, const ReportOptions& options) {
  PaperFigures out;
  const std::vector<RunInfo> runs = experiment_runs(db, experiment);
  if (runs.empty()) {
    out.missing.push_back({"all", "experiment " + experiment + " has no runs in the database"});
    return out;
  }
  // Each group alone: data one of them cannot use (a NULL or a text where a figure needs a
  // number) fails that group, named, and the others are drawn.
  const auto drawn = [&](const char* group, const auto& draw) {
    try {
      draw();
    } catch (const std::exception& e) {
      out.missing.push_back({group, std::string("not drawn: ") + e.what()});
    }
  };
  drawn("fig2-4 (time series)", [&] { time_figures(db, experiment, runs, options, out); });
  drawn("fig5-6 (maps)", [&] { map_figures(db, experiment, runs, workdir, options, out); });
  drawn("fig7 (samples)", [&] { sample_figures(db, experiment, runs, options, out); });
  drawn("claims", [&] { claims_figures(db, experiment, runs, out); });
  drawn("drive", [&] { drive_figures(db, experiment, out); });
  return out;
}

}  // namespace gsx::report
