// `gsx import liggghts --atoms ATOMS.dump --contacts CONTACTS.dump --gouge-types 1
// (--compute-keywords K | --liggghts-input IN) --material Y,NU [--normal-stress S] -w W`: a sheared
// layer that LIGGGHTS ran, brought into a workdir as an imported run of its own experiment. The
// dumps are read and checked whole first (bad input: file, line and reason, exit kBadInput,
// nothing written); then they are copied into W/imports/<sha256>.dump, and the run's stages run
// as `gsx run` runs an experiment's: an import stage (stages/import_stage.cpp) in place of pack,
// consolidate and shear, then gsx's own analyze, events and report stages, into the same tables,
// figures and VTK files. The experiment's description and the import stage's parameters carry
// the files' SHA-256; the same command again resumes, or finds everything done.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/liggghts_options.hpp"
#include "cli/run_summary.hpp"
#include "exec/child_process.hpp"
#include "exec/cpu_allocation.hpp"
#include "exec/local_executor.hpp"
#include "exec/run_experiment.hpp"
#include "experiment/schema_validator.hpp"
#include "experiment/units.hpp"
#include "liggghts/dump_layer.hpp"
#include "network_io/input_error.hpp"
#include "stages/physics_version.hpp"
#include "util/atomic_file.hpp"
#include "util/sha256.hpp"

namespace gsx::cli {
namespace {

using nlohmann::json;

struct ImportArguments {
  std::string atoms;
  std::string contacts;
  std::vector<int> gouge_types;
  std::string compute_keywords;
  std::string liggghts_input;
  std::string material;
  std::string timestep;
  std::string normal_stress;
  std::string protocol = "constant_pressure";
  std::string name = "liggghts";
  std::string label = "liggghts";
  std::string workdir;
  bool vtk = true;
  int jobs = exec::available_cpus();
  std::string progress = "auto";
};

// What the dumps say of the run, read whole before anything is written.
struct ImportedRunSummary {
  std::size_t timesteps = 0;
  std::size_t grains = 0;
  std::array<double, 3> box{};  // lx, ly, lz
  double mean_normal_stress = 0;
  double shear_velocity = 0;  // the top plate's mean over the run
  double snapshot_interval = 0;
};

// Converts every shared timestep (as the import stage will) to check the files and measure the
// run. `applied_stress` and `drive_velocity` only scale mu and I, which are not used here.
ImportedRunSummary read_run(const ImportArguments& args, const liggghts::DumpLayerOptions& options,
                            const std::vector<std::string>& keywords) {
  ImportedRunSummary run;
  double stress = 0;
  dem::LayerSample last;
  try {
    run.timesteps = liggghts::read_layer_run(
        args.atoms, args.contacts, keywords, options,
        [&](const liggghts::DumpLayerFrame& frame, std::size_t k, std::size_t) {
          if (k == 0) {
            run.box = frame.box;
            run.grains = frame.snapshot.grain_count;
          }
          stress += frame.sample.normal_stress;
          last = frame.sample;
        });
  } catch (const network_io::InputError& e) {
    throw UserError(e.what(), kBadInput);
  } catch (const std::invalid_argument& e) {
    throw UserError(fmt::format("{}: {}", args.contacts, e.what()), kBadInput);
  }
  if (run.timesteps < 2) {
    throw UserError(fmt::format("{} and {} share {} timestep(s); a run needs two at least",
                                args.atoms, args.contacts, run.timesteps),
                    kBadInput);
  }
  run.mean_normal_stress = stress / static_cast<double>(run.timesteps);
  run.shear_velocity = last.shear_displacement / last.time;
  run.snapshot_interval = last.time / static_cast<double>(run.timesteps - 1);
  return run;
}

// The file's SHA-256, with a copy of it kept as W/imports/<sha256>.dump (written whole; a copy
// that no longer matches its name, damaged since, is replaced from the source).
json import_file(const exec::Workdir& workdir, const std::string& source) {
  const std::string sha = util::sha256_file(source);
  const std::filesystem::path relative = std::filesystem::path("imports") / (sha + ".dump");
  const auto copy = workdir.root / relative;
  const bool damaged = std::filesystem::exists(copy) && util::sha256_file(copy) != sha;
  if (damaged)
    spdlog::warn("{} no longer matches its SHA-256: copied again from {}", copy.string(), source);
  if (!std::filesystem::exists(copy) || damaged) {
    std::filesystem::create_directories(copy.parent_path());
    const auto temporary = copy.parent_path() / (".tmp." + sha);
    try {
      std::filesystem::copy_file(source, temporary,
                                 std::filesystem::copy_options::overwrite_existing);
      util::publish_file(temporary, copy);
    } catch (...) {
      // A disk that fills up keeps no partial copy.
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw;
    }
  }
  return {{"file", relative.string()}, {"sha256", sha}};
}

// The analysis and output settings of an experiment's defaults, with the dumps' cadence.
json default_section(const char* name) {
  const auto& schema = experiment::experiment_schema();
  const auto section = schema.find_dotted(schema.root().at("$defs").at("configuration"), name);
  experiment::Diagnostics unused;
  return schema.canonicalize(*section, json::object(), std::string("/") + name, unused);
}

experiment::Experiment imported_experiment(const ImportArguments& args, const json& import,
                                           const ImportedRunSummary& run, double applied_stress) {
  json outputs = default_section("outputs");
  outputs["sample_interval"] = run.snapshot_interval;
  outputs["snapshot_interval"] = run.snapshot_interval;
  outputs["slip_snapshot_interval"] = 0.0;
  outputs["vtk"] = args.vtk;
  const json config{
      {"import", import},
      {"box", {{"lx", run.box[0]}, {"ly", run.box[1]}, {"lz", run.box[2]}}},
      {"loading", {{"protocol", args.protocol}, {"confining_stress", applied_stress}}},
      {"outputs", outputs},
      {"analysis", default_section("analysis")}};
  experiment::Experiment e;
  e.name = args.name;
  // The paths as given go to `source` (updated at every import), not into the hashed document:
  // the same files imported from elsewhere are the same experiment, not a second version.
  e.source = fmt::format("gsx import liggghts --atoms {} --contacts {}", args.atoms, args.contacts);
  e.canonical = {
      {"name", args.name},
      {"description",
       fmt::format("A LIGGGHTS run imported by gsx import liggghts: atoms dump SHA-256 {}, "
                   "contacts dump SHA-256 {}; {} timesteps, {} grains, mu = tau / {:g} Pa",
                   import.at("atoms").at("sha256").get<std::string>(),
                   import.at("contacts").at("sha256").get<std::string>(), run.timesteps, run.grains,
                   applied_stress)},
      {"run", config}};
  e.hash = util::sha256_hex(e.canonical.dump());
  e.analyze_threads = args.jobs;
  experiment::RunSpec spec;
  spec.label = args.label;
  spec.config = config;
  spec.protocol = args.protocol;
  spec.confining_stress = applied_stress;
  spec.shear_velocity = run.shear_velocity;
  spec.n_particles = static_cast<std::int64_t>(run.grains);
  e.runs.push_back(std::move(spec));
  return e;
}

void import_liggghts(const ImportArguments& args, int& exit_code) {
  if (const auto problem = experiment::name_problem(args.name)) {
    throw UserError("--name " + *problem, kUsage);
  }
  const auto keywords =
      compute_keywords_option(args.compute_keywords, args.liggghts_input, "gsx import liggghts");
  liggghts::DumpLayerOptions options;
  options.gouge_types = args.gouge_types;
  options.material = parse_material_option(args.material);
  if (!(options.material.density > 0)) {
    throw UserError(fmt::format("--material \"{}\": an import needs the density too, "
                                "YOUNGS_MODULUS,POISSON_RATIO,DENSITY (the grains' masses: the "
                                "kinetic energy and the inertial number)",
                                args.material),
                    kUsage);
  }
  if (!args.timestep.empty()) {
    options.timestep = quantity_option(args.timestep, "--dt", "s");
  } else if (!args.liggghts_input.empty()) {
    try {
      options.timestep = network_io::input_script_timestep(args.liggghts_input);
    } catch (const std::invalid_argument& e) {
      throw UserError(e.what(), kBadInput);
    }
  } else {
    throw UserError("gsx import liggghts: give --dt (the LIGGGHTS timestep) or --liggghts-input",
                    kUsage);
  }
  options.applied_stress = args.normal_stress.empty()
                               ? 1.0
                               : quantity_option(args.normal_stress, "--normal-stress", "Pa");
  const ImportedRunSummary run = read_run(args, options, keywords);
  options.drive_velocity = run.shear_velocity;
  if (args.normal_stress.empty()) {
    options.applied_stress = run.mean_normal_stress;
    if (!(options.applied_stress > 0)) {
      throw UserError(fmt::format("the top plate of {} carries no mean load ({} Pa); give "
                                  "--normal-stress",
                                  args.atoms, run.mean_normal_stress),
                      kBadInput);
    }
  }

  const exec::Workdir workdir{
      std::filesystem::absolute(args.workdir.empty() ? std::filesystem::path("runs") / args.name
                                                     : std::filesystem::path(args.workdir))};
  if (recorded_origin(workdir, args.name) == "file") {
    throw UserError(fmt::format("--name {}: {} holds a gsx experiment of that name (gsx run); "
                                "give the import another --name",
                                args.name, workdir.root.string()),
                    kBadInput);
  }
  std::filesystem::create_directories(workdir.root);
  set_up_logging(workdir.log_file());
  if (args.normal_stress.empty()) {
    spdlog::info(
        "mu = tau / {:.6g} Pa, the mean normal stress on the top plate (--normal-stress "
        "sets the applied one)",
        options.applied_stress);
  }
  json import = liggghts::to_json(options);
  import["engine"] = "liggghts";
  import["atoms"] = import_file(workdir, args.atoms);
  import["contacts"] = import_file(workdir, args.contacts);
  import["compute_keywords"] = keywords;
  const auto experiment = imported_experiment(args, import, run, options.applied_stress);
  const std::string version = stages::physics_version();
  const auto plan = dag::build_plan(experiment, version);
  exec::RunOptions run_options;
  run_options.terminal =
      args.progress == "bar" || (args.progress == "auto" && ::isatty(STDERR_FILENO));
  run_options.physics_version = version;
  exec::LocalExecutor executor(args.jobs, {exec::current_executable().string(), "worker"});
  exec::RunSummary summary;
  try {
    summary = exec::run_experiment(experiment, plan, workdir, run_options, executor);
  } catch (const exec::WorkdirLocked& e) {
    throw UserError(e.what(), kLocked);
  }
  exit_code = log_run_summary(experiment, summary, workdir);
}

}  // namespace

void add_import_command(CLI::App& app, int& exit_code) {
  auto* command =
      app.add_subcommand("import", "Bring a run of another code into a workdir, analysed by gsx");
  command->require_subcommand(1);
  auto* liggghts = command->add_subcommand(
      "liggghts",
      "A sheared layer LIGGGHTS ran (its atoms and pair/gran/local dumps) as a run of gsx: "
      "network measures, time series, slip events, figures and VTK files in the workdir's "
      "database");
  auto args = std::make_shared<ImportArguments>();
  liggghts->add_option("--atoms", args->atoms, "dump custom of the atoms: id type x y z radius")
      ->required()
      ->check(CLI::ExistingFile);
  liggghts
      ->add_option("--contacts", args->contacts,
                   "dump local of compute pair/gran/local, with id, force and delta")
      ->required()
      ->check(CLI::ExistingFile);
  liggghts
      ->add_option("--gouge-types", args->gouge_types,
                   "The atom types of the gouge; the others are the plates' grains")
      ->required();
  liggghts->add_option("--compute-keywords", args->compute_keywords,
                       "The compute pair/gran/local's keywords, e.g. \"id force delta\"");
  liggghts
      ->add_option("--liggghts-input", args->liggghts_input,
                   "The run's input script: the compute's keywords and the timestep")
      ->check(CLI::ExistingFile);
  liggghts
      ->add_option("--material", args->material,
                   "YOUNGS_MODULUS,POISSON_RATIO,DENSITY (SI) of the grains: k_n, k_t, the PE "
                   "and the masses")
      ->required();
  liggghts->add_option("--dt", args->timestep,
                       "The timestep, e.g. \"1e-8 s\" (default: the input script's)");
  liggghts->add_option("--normal-stress", args->normal_stress,
                       "The normal stress the run applied, e.g. \"500 kPa\": mu = tau / it "
                       "(default: the top plate's mean)");
  liggghts->add_option("--protocol", args->protocol, "How the load was held")
      ->check(CLI::IsMember({"constant_pressure", "constant_force"}))
      ->capture_default_str();
  liggghts->add_option("--name", args->name, "The experiment's name")->capture_default_str();
  liggghts->add_option("--label", args->label, "The run's label")->capture_default_str();
  liggghts->add_option("--workdir,-w", args->workdir, "Workdir (default: runs/<name>)");
  liggghts->add_flag("!--no-vtk", args->vtk, "Write no VTK files of the snapshots");
  liggghts->add_option("--jobs,-j", args->jobs, "Cores to use")->check(CLI::PositiveNumber);
  liggghts
      ->add_option("--progress", args->progress,
                   "bar (redrawn line), log (periodic lines) or auto (bar on a terminal)")
      ->check(CLI::IsMember({"auto", "bar", "log"}))
      ->capture_default_str();
  liggghts->callback([args, &exit_code] { import_liggghts(*args, exit_code); });
}

}  // namespace gsx::cli
