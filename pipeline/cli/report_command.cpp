// `gsx report`: draws the figures of a workdir's newest experiment from its database.
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "exec/workdir.hpp"
#include "report/run_figures.hpp"
#include "store/results_store.hpp"
#include "util/atomic_file.hpp"

namespace gsx::cli {
namespace {

std::vector<report::RunSeries> load_runs(store::Database& db, const std::string& experiment) {
  std::vector<report::RunSeries> runs;
  auto run_rows = db.prepare(
      "SELECT r.run_id, r.run_label FROM runs r JOIN experiments e USING (experiment_id) "
      "WHERE e.name = ? AND e.last_run_at = (SELECT max(last_run_at) FROM experiments WHERE name "
      "= e.name) ORDER BY r.run_id");
  run_rows.bind(1, experiment);
  auto series = db.prepare(
      "SELECT time, mu, thickness, porosity, z_mean FROM run_time_series WHERE run_id = ? "
      "ORDER BY time");
  auto network =
      db.prepare("SELECT time, b_mean, z_mean FROM run_network WHERE run_id = ? ORDER BY snapshot");
  while (run_rows.step()) {
    report::RunSeries run;
    run.label = run_rows.column_text(1);
    series.bind(1, run_rows.column_int(0));
    while (series.step()) {
      run.time.push_back(series.column_double(0));
      run.mu.push_back(series.column_double(1));
      run.thickness.push_back(series.column_double(2));
      run.porosity.push_back(series.column_double(3));
      run.z_mean.push_back(series.column_double(4));
    }
    series.reset();
    network.bind(1, run_rows.column_int(0));
    while (network.step()) {
      run.snapshot_time.push_back(network.column_double(0));
      run.b_mean.push_back(network.column_double(1));
      run.snapshot_z_mean.push_back(network.column_double(2));
    }
    network.reset();
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace

void add_report_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand(
      "report", "Draw the figures (SVG) of a workdir's newest experiment from its database");
  struct Options {
    std::string workdir = "runs/quickstart";
    std::string output;
  };
  auto options = std::make_shared<Options>();
  command->add_option("--workdir,-w", options->workdir, "Workdir")->capture_default_str();
  command->add_option("--output,-o", options->output,
                      "Directory for the figures (default: <workdir>/figures)");
  command->callback([options, &exit_code] {
    const exec::Workdir workdir{options->workdir};
    try {
      auto store = store::ResultsStore::open_read_only(workdir.database());
      auto newest = store.database().prepare(
          "SELECT name FROM experiments ORDER BY last_run_at DESC LIMIT 1");
      if (!newest.step()) throw UserError("no experiment recorded in " + options->workdir);
      const std::string name = newest.column_text(0);
      const auto figures = report::experiment_figures(name, load_runs(store.database(), name));
      const std::filesystem::path out =
          options->output.empty() ? workdir.figures() : std::filesystem::path(options->output);
      std::filesystem::create_directories(out);
      for (const auto& f : figures) util::write_file_atomically(out / f.file_name, f.svg);
      fmt::print("{} figure(s) of {} in {}\n", figures.size(), name, out.string());
    } catch (const store::SqliteError& e) {
      throw UserError(e.what(), kBadInput);
    }
    exit_code = kOk;
  });
}

}  // namespace gsx::cli
