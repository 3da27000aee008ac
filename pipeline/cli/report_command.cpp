// `gsx report`: the paper's figures of a workdir's experiment from its database, as SVG and PNG,
// with DIR/figures/index.html (report/report_page.hpp).
#include <fmt/format.h>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "exec/workdir.hpp"
#include "report/report_page.hpp"
#include "store/results_store.hpp"

namespace gsx::cli {

void add_report_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand(
      "report",
      "Draw the paper's figures (SVG and PNG) of a workdir's experiment from its database, with "
      "an HTML page of them all (<workdir>/figures/index.html)");
  struct Options {
    std::string workdir = "runs/quickstart";
    std::string output;
    std::string experiment;
    std::optional<long> event;
    std::optional<long> snapshot;
    double after_strain = 0.3;
  };
  auto options = std::make_shared<Options>();
  command->add_option("--workdir,-w", options->workdir, "Workdir")->capture_default_str();
  command->add_option("--output,-o", options->output,
                      "Directory for the figures (default: <workdir>/figures)");
  command->add_option("--experiment", options->experiment,
                      "Experiment name (default: the one run last in the workdir)");
  command->add_option("--event", options->event,
                      "Fig. 2c-d: the slip event (event_index) to zoom on (default: the largest "
                      "friction drop)");
  command->add_option("--snapshot", options->snapshot,
                      "Figs. 5-6: the snapshot to map (default: one in a stick phase)");
  command
      ->add_option("--after-strain", options->after_strain,
                   "Figs. 5-7: leave out the shear before this strain (the transient)")
      ->check(finite_at_least(0.0))
      ->capture_default_str();
  command->callback([options, &exit_code] {
    const exec::Workdir workdir{options->workdir};
    try {
      auto store =
          store::ResultsStore::open_read_only(workdir.database(), !exec::workdir_in_use(workdir));
      std::string name = options->experiment;
      if (name.empty()) {
        auto newest = store.database().prepare(
            "SELECT name FROM experiments ORDER BY last_run_at DESC LIMIT 1");
        if (!newest.step()) throw UserError("no experiment recorded in " + options->workdir);
        name = newest.column_text(0);
      }
      // Checked before anything is written: the page of an unknown experiment would replace a
      // good one with an empty one.
      auto known = store.database().prepare("SELECT 1 FROM experiments WHERE name = ?1");
      known.bind(1, name);
      if (!known.step()) {
        auto names = store.database().prepare(
            "SELECT group_concat(name, ', ') FROM (SELECT DISTINCT name FROM experiments)");
        names.step();
        throw UserError(fmt::format("--experiment {}: no such experiment in {} (it holds: {})",
                                    name, options->workdir, names.column_text(0)),
                        kBadInput);
      }
      const std::filesystem::path out =
          options->output.empty() ? workdir.figures() : std::filesystem::path(options->output);
      const report::ReportResult result =
          report::write_report(store.database(), name, workdir.root, out,
                               {options->event, options->snapshot, options->after_strain});
      for (const auto& file : result.written) fmt::print("wrote {}\n", file);
      if (!result.unchanged.empty()) {
        fmt::print("unchanged: {}\n", fmt::join(result.unchanged, ", "));
      }
      for (const auto& p : result.not_applicable) {
        fmt::print("not drawn: {}: {}\n", p.figure, p.message);
      }
      for (const auto& p : result.missing) {
        fmt::print(stderr, "error: {}: {}\n", p.figure, p.message);
      }
      exit_code = result.missing.empty() ? kOk : kFailure;
    } catch (const store::SqliteError& e) {
      throw UserError(e.what(), kBadInput);
    }
  });
}

}  // namespace gsx::cli
