#pragma once
// The paper's figures from a workdir's database (and the particle files it references), for one
// experiment: figs. 2a-b and 2c-d (zoomed on one slip), 3, 4, 5, 6, 7a, 7b and the slip
// statistics against the confining stress. Each figure keeps the queries it was drawn from.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/chart.hpp"
#include "report/query_table.hpp"
#include "store/sqlite.hpp"

namespace gsx::report {

struct PaperFigure {
  std::string name;     // files <name>.svg and <name>.png
  std::string caption;  // what it shows, and where it departs from the paper's
  Chart chart;
  std::vector<FigureQuery> queries;
};

struct ReportOptions {
  std::optional<long> event;     // fig. 2c-d: this event_index (default: the largest drop)
  std::optional<long> snapshot;  // figs. 5-6: this snapshot (default: one in a stick phase)
  double after_strain = 0.3;     // fig. 7a: snapshots after this shear strain (the transient)
};

// A figure that applies to the experiment but lacks data, or does not apply to it.
struct FigureProblem {
  std::string figure;
  std::string message;  // names the run and what is missing
};

struct PaperFigures {
  std::vector<PaperFigure> figures;
  std::vector<FigureProblem> missing;         // applies, data missing: an error
  std::vector<FigureProblem> not_applicable;  // e.g. fig. 6 without samples I-IV
};

// One run of the experiment, as the figures need it.
struct RunInfo {
  long id = 0;
  std::string label;
  std::string sample;           // "" outside an aspect-ratio series
  std::string protocol;         // constant_pressure or constant_force
  double confining_stress = 0;  // Pa, nominal
  double drive_stiffness = 0;   // N/m; > 0: a spring-slider (said in the titles)
  double lx = 0, ly = 0, lz = 0;
};

std::vector<RunInfo> experiment_runs(store::Database& db, const std::string& experiment);

PaperFigures paper_figures(store::Database& db, const std::string& experiment,
                           const std::filesystem::path& workdir, const ReportOptions& options);

// The figure families (report/*_figures.cpp), each adding what it draws or why it cannot.
void time_figures(store::Database& db, const std::string& experiment,
                  const std::vector<RunInfo>& runs, const ReportOptions& options,
                  PaperFigures& out);
void map_figures(store::Database& db, const std::string& experiment,
                 const std::vector<RunInfo>& runs, const std::filesystem::path& workdir,
                 const ReportOptions& options, PaperFigures& out);
void sample_figures(store::Database& db, const std::string& experiment,
                    const std::vector<RunInfo>& runs, const ReportOptions& options,
                    PaperFigures& out);

// The claims statistics of each run: stacked profiles around slips and ROC curves.
void claims_figures(store::Database& db, const std::string& experiment,
                    const std::vector<RunInfo>& runs, PaperFigures& out);
// For an experiment whose runs differ in drive velocity: the claims statistics against I.
void drive_figures(store::Database& db, const std::string& experiment, PaperFigures& out);
// A run's name in titles, with the spring-slider departure said when it has one.
std::string run_title(const RunInfo& run);

}  // namespace gsx::report
