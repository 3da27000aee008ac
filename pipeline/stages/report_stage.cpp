// report: the quick-look figures (SVG and PNG) of every run of the experiment, from the events
// stages' inputs (the shear segments' time series and the analyze stages' network measures), and
// a .pvd collection per run of the analyze stages' VTK files.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include "report/run_figures.hpp"
#include "stages/engine_stages.hpp"
#include "util/atomic_file.hpp"
#include "util/tsv.hpp"
#include "vtk/vtk_polydata.hpp"

namespace gsx::stages {
namespace {

void append(std::vector<double>& to, const std::vector<double>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

report::RunSeries load_run(const StageInput& events, const std::string& label) {
  report::RunSeries run;
  run.label = label;
  for (const auto& key : events.spec.inputs) {
    const auto dir = events.directory.parent_path() / key;
    const auto spec =
        StageSpec::from_json(nlohmann::json::parse(util::read_text_file(dir / kStageSpecFile)));
    if (spec.kind == dag::StageKind::shear || spec.kind == dag::StageKind::import) {
      // An imported run's drive is the other engine's; its input script says which.
      if (spec.kind == dag::StageKind::shear) {
        run.drive_stiffness = spec.params.at("shear").at("drive_stiffness").get<double>();
      }
      const auto t = util::read_tsv(dir / "time_series.tsv");
      append(run.time, t.numbers("time"));
      append(run.mu, t.numbers("mu"));
      append(run.thickness, t.numbers("thickness"));
      append(run.porosity, t.numbers("porosity"));
      append(run.z_mean, t.numbers("z_mean"));
    } else if (spec.kind == dag::StageKind::analyze) {
      const auto t = util::read_tsv(dir / "network.tsv");
      append(run.snapshot_time, t.numbers("time"));
      append(run.b_mean, t.numbers("b_mean"));
      append(run.snapshot_z_mean, t.numbers("z_mean"));
    }
  }
  return run;
}

// The run's VTK files as a .pvd time series for W/vtk/ (the orchestrator copies it there): every
// snapshot of the analyze stages that wrote VTK files, at its time since the start of shear, in
// three parts (particles, contacts, box), paths relative to W/vtk/.
std::vector<vtk::CollectionEntry> vtk_collection(const StageInput& events) {
  std::vector<vtk::CollectionEntry> entries;
  for (const auto& key : events.spec.inputs) {
    const auto dir = events.directory.parent_path() / key;
    if (!std::filesystem::exists(dir / "vtk")) continue;
    const auto t = util::read_tsv(dir / "network.tsv");
    const auto snapshots = t.numbers("snapshot");
    const auto times = t.numbers("time");
    for (std::size_t k = 0; k < snapshots.size(); ++k) {
      const auto index = static_cast<std::size_t>(snapshots[k]);
      int part = 0;
      for (const char* kind : {"particles", "contacts", "box"}) {
        entries.push_back(
            {times[k], part++, fmt::format("../stages/{}/vtk/{}_{:06}.vtp", key, kind, index)});
      }
    }
  }
  return entries;
}

}  // namespace

void run_report_stage(StageContext& context) {
  const auto& labels = context.params().at("runs");
  std::vector<report::RunSeries> runs;
  for (std::size_t i = 0; i < context.inputs().size(); ++i) {
    runs.push_back(load_run(context.inputs()[i], labels.at(i).get<std::string>()));
  }
  const auto figures =
      report::experiment_figures(context.params().at("experiment").get<std::string>(), runs);
  for (const auto& figure : figures) {
    context.write_artifact(figure.name + ".svg", report::render_svg(figure.chart));
    context.write_artifact(figure.name + ".png", report::render_png(figure.chart));
  }
  for (std::size_t i = 0; i < context.inputs().size(); ++i) {
    const auto entries = vtk_collection(context.inputs()[i]);
    if (entries.empty()) continue;
    std::filesystem::create_directories(context.directory() / "vtk");
    context.write_artifact("vtk/" + report::file_safe(runs[i].label) + ".pvd",
                           vtk::format_collection(entries));
  }
  spdlog::info("{} figure(s) for {} run(s)", figures.size(), runs.size());
  context.report_progress(1.0, "report");
}

}  // namespace gsx::stages
