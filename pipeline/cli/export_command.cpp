// `gsx export liggghts -w W [--run LABEL] --out DIR [--displacement D]`: a run's consolidated
// layer, or a continued run's state where it starts (its source's segment; a steady state), as
// a LIGGGHTS data file and input script (liggghts/layer_export.hpp), so that LIGGGHTS can shear
// the same layer as the run does; DIR gets layer.data and layer.in.
#include <fmt/format.h>

#include <gsx/dem/layer.hpp>
#include <gsx/dem/world.hpp>
#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "exec/workdir.hpp"
#include "experiment/continuation.hpp"
#include "experiment/physics_checks.hpp"
#include "layer/layer_config.hpp"
#include "liggghts/layer_export.hpp"
#include "store/results_store.hpp"
#include "util/atomic_file.hpp"

namespace gsx::cli {
namespace {

struct ExportArguments {
  std::string workdir = "runs/quickstart";
  std::string run;
  std::string out;
  std::string displacement;  // of shear, e.g. "0.5 mm"; empty: the run's shear.displacement
};

void export_liggghts(const ExportArguments& args) {
  const exec::Workdir workdir{args.workdir};
  std::string label;
  nlohmann::json config;
  std::string stage_key;
  std::string role;
  {
    if (!std::filesystem::exists(workdir.database())) {
      throw UserError("no results database at " + workdir.database().string() +
                          ": not a workdir, or gsx run has not run there",
                      kBadInput);
    }
    auto store =
        store::ResultsStore::open_read_only(workdir.database(), !exec::workdir_in_use(workdir));
    // The run's newest version (the experiment run last that has it).
    auto s = store.database().prepare(
        "SELECT r.run_id, r.run_label, r.config_json FROM runs r "
        "JOIN experiments e ON e.experiment_id = r.experiment_id "
        "WHERE ?1 = '' OR r.run_label = ?1 ORDER BY e.last_run_at DESC, r.run_id LIMIT 1");
    s.bind(1, args.run);
    if (!s.step()) {
      throw UserError(args.run.empty() ? "no run recorded in " + args.workdir
                                       : "no run \"" + args.run + "\" in " + args.workdir);
    }
    const std::int64_t run_id = s.column_int(0);
    label = s.column_text(1);
    config = nlohmann::json::parse(s.column_text(2));
    // A continued run starts from its source's segment before its own first one.
    role = experiment::is_continued(config)
               ? fmt::format("source/shear/{}", experiment::shared_segment_count(config) - 1)
               : "consolidate";
    auto stage = store.database().prepare(
        "SELECT stage_key FROM run_stages WHERE run_id = ?1 AND role = ?2");
    stage.bind(1, run_id).bind(2, role);
    if (!stage.step()) {
      auto imported = store.database().prepare(
          "SELECT 1 FROM run_stages WHERE run_id = ?1 AND role = 'import'");
      imported.bind(1, run_id);
      if (imported.step()) {
        throw UserError(fmt::format("run {} was imported from LIGGGHTS dumps (gsx import): it "
                                    "has no consolidated gsx layer to export; its dumps are "
                                    "under {}/imports/",
                                    label, args.workdir),
                        kBadInput);
      }
      throw UserError(fmt::format("run {} has no {} stage", label, role));
    }
    stage_key = stage.column_text(0);
  }
  const auto checkpoint = workdir.stages() / stage_key / "layer.ckpt";
  if (!std::filesystem::exists(checkpoint)) {
    throw UserError(
        fmt::format("run {}: its {} stage has not finished ({} is missing); "
                    "gsx run first",
                    label, role, checkpoint.string()));
  }
  const dem::ShearedLayer layer = dem::ShearedLayer::load(checkpoint, 1);
  // What the run shears at from there: a continued run's continuation.
  const nlohmann::json sheared = experiment::sheared_configuration(config);
  const layer::LayerConfig c = layer::layer_config(sheared);
  const double displacement = args.displacement.empty()
                                  ? c.displacement
                                  : quantity_option(args.displacement, "--displacement", "m");
  const double steps = displacement / c.shear.velocity / layer.world().params().timestep;
  if (!(steps <= experiment::kMaxShearSteps)) {
    throw UserError(
        fmt::format("--displacement \"{}\": the shear would take {:.1e} steps of {:g} s "
                    "(more than {:.0e})",
                    args.displacement, steps, layer.world().params().timestep,
                    experiment::kMaxShearSteps),
        kUsage);
  }
  liggghts::LayerExportOptions options;
  options.shear_velocity = c.shear.velocity;
  options.snapshot_interval = c.shear.snapshot_interval;
  options.sample_interval = c.shear.sample_interval;
  options.steps = layer.steps_for(displacement / c.shear.velocity);
  if (c.spec.plate_mass > 0) options.plate_mass = c.spec.plate_mass;
  options.provenance =
      fmt::format("run {} of {} ({} stage {})", label, args.workdir, role, stage_key.substr(0, 12));
  const liggghts::LayerExport files = liggghts::export_layer(layer, options);
  const std::filesystem::path out(args.out);
  std::filesystem::create_directories(out);
  util::write_file_atomically(out / "layer.data", files.data);
  util::write_file_atomically(out / "layer.in", files.script);
  fmt::print("wrote {} and {}: {} atoms, {} steps ({:g} m of shear)\n",
             (out / "layer.data").string(), (out / "layer.in").string(),
             layer.world().particles().size(), options.steps, displacement);
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto* command = app.add_subcommand("export", "Write a run of a workdir in another code's format");
  command->require_subcommand(1);
  auto* liggghts = command->add_subcommand(
      "liggghts",
      "A run's consolidated layer, or a continued run's starting state, as a LIGGGHTS data file "
      "and input script (layer.data, layer.in) that shear it as gsx does");
  auto args = std::make_shared<ExportArguments>();
  liggghts->add_option("--workdir,-w", args->workdir, "Workdir")->capture_default_str();
  liggghts->add_option("--run", args->run,
                       "Run label (default: the first of the newest experiment)");
  liggghts->add_option("--out", args->out, "Output directory")->required();
  liggghts->add_option("--displacement", args->displacement,
                       "Shear displacement of the LIGGGHTS run, e.g. \"0.5 mm\" or a number in m "
                       "(default: the run's)");
  liggghts->callback([args, &exit_code] {
    export_liggghts(*args);
    exit_code = kOk;
  });
}

}  // namespace gsx::cli
