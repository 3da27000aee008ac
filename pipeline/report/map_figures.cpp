// Figs. 5 and 6: maps of one snapshot, grains drawn as discs of their radius on the x-y plane.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "report/paper_figures.hpp"
#include "report/run_figures.hpp"
#include "util/sha256.hpp"
#include "util/tsv.hpp"

namespace gsx::report {
namespace {

// Snapshots this close to a slip event are not in a stick phase.
constexpr double kSlipMargin = 50e-6;  // s

struct Grains {
  long snapshot = 0;
  std::vector<double> x, y, radius, b, pe, z_contacts;
};

// The snapshot of a run to map: the one asked for, else the middle stick snapshot after the
// transient (shear strain options.after_strain), away from every slip event.
std::optional<long> pick_snapshot(store::Database& db, const FigureQuery& q, const RunInfo& run,
                                  const ReportOptions& options) {
  if (options.snapshot) return options.snapshot;
  const QueryTable rows = run_query(db, q);
  std::vector<long> stick, steady;
  const auto& is_stick = rows.numbers("stick");
  for (std::size_t i = 0; i < rows.rows(); ++i) {
    if (is_stick[i] != 1) continue;
    const auto snapshot = static_cast<long>(rows.numbers("snapshot")[i]);
    stick.push_back(snapshot);
    if (rows.numbers("shear_displacement")[i] >= options.after_strain * run.ly) {
      steady.push_back(snapshot);
    }
  }
  const std::vector<long>& from = steady.empty() ? stick : steady;
  if (from.empty()) return std::nullopt;
  return from[from.size() / 2];
}

FigureQuery stick_query(const std::string& experiment, const RunInfo& run) {
  return {"snapshots of a run, in a stick phase or not",
          fmt::format("SELECT n.snapshot, n.time, n.shear_displacement,\n"
                      "       NOT EXISTS (SELECT 1 FROM run_slip_events e WHERE e.run_id = "
                      "n.run_id\n"
                      "                    AND n.time BETWEEN e.t_start - {0:g} AND e.t_end + "
                      "{0:g}) AS stick\n"
                      "  FROM run_network n\n"
                      " WHERE n.experiment = :experiment AND n.run_label = :run ORDER BY "
                      "n.snapshot;",
                      kSlipMargin),
          {{"experiment", experiment}, {"run", run.label}}};
}

// The grains of one snapshot with their centres in the middle half of the layer's depth (a slab
// through z; the paper's maps show the layer's face).
std::optional<Grains> load_grains(store::Database& db, const FigureQuery& files, long snapshot,
                                  const std::filesystem::path& workdir, std::string& problem) {
  const QueryTable rows = run_query(db, files);
  for (std::size_t i = 0; i < rows.rows(); ++i) {
    if (static_cast<long>(rows.numbers("snapshot")[i]) != snapshot) continue;
    const std::filesystem::path file = workdir / rows.texts("file")[i];
    if (!std::filesystem::exists(file)) {
      problem = "its particle file " + file.string() + " is missing";
      return std::nullopt;
    }
    // A file cut at a row boundary still parses: only its hash tells it from the one analysed.
    if (util::sha256_file(file) != rows.texts("sha256")[i]) {
      problem = "its particle file " + file.string() +
                " does not match the SHA-256 its analyze stage recorded (damaged or cut short; "
                "gsx run recomputes it)";
      return std::nullopt;
    }
    std::vector<double> x, y, z, radius, b, pe, zc;
    try {
      const util::TsvTable t = util::read_tsv(file);
      x = t.numbers("x"), y = t.numbers("y"), z = t.numbers("z"), radius = t.numbers("radius"),
      b = t.numbers("b"), pe = t.numbers("pe"), zc = t.numbers("z_contacts");
    } catch (const std::exception& e) {
      problem = "its particle file " + file.string() + " cannot be read: " + e.what();
      return std::nullopt;
    }
    if (z.size() != static_cast<std::size_t>(rows.numbers("particles")[i])) {
      problem = fmt::format("its particle file {} holds {} grains, its analyze stage wrote {}",
                            file.string(), z.size(), rows.numbers("particles")[i]);
      return std::nullopt;
    }
    if (z.empty()) {
      problem = "its particle file " + file.string() + " has no grains";
      return std::nullopt;
    }
    const auto [lo, hi] = std::minmax_element(z.begin(), z.end());
    const double from = *lo + 0.25 * (*hi - *lo), to = *hi - 0.25 * (*hi - *lo);
    Grains g;
    g.snapshot = snapshot;
    for (std::size_t k = 0; k < z.size(); ++k) {
      if (z[k] < from || z[k] > to) continue;
      g.x.push_back(1e3 * x[k]);
      g.y.push_back(1e3 * y[k]);
      g.radius.push_back(1e3 * radius[k]);
      g.b.push_back(b[k]);
      g.pe.push_back(pe[k]);
      g.z_contacts.push_back(zc[k]);
    }
    return g;
  }
  problem = fmt::format("snapshot {} has no particle file (analyze stage)", snapshot);
  return std::nullopt;
}

Panel map_panel(const std::string& title, const Grains& g, const std::vector<double>& value,
                const std::string& label, bool log) {
  Panel p{title, {"x (mm)"}, {"y (mm)"}, {}, {}, {}, {}};
  p.discs = Discs{g.x, g.y, g.radius, value, label, log, {}, {}};
  return p;
}

constexpr const char* kBMapLabel = "b (normalised, log scale)";
constexpr const char* kSlab = "a slab: the middle half of the depth";

void fig5(store::Database& db, const std::string& experiment, const RunInfo& run,
          const std::filesystem::path& workdir, const ReportOptions& options, PaperFigures& out) {
  const std::string name = "fig5_" + file_safe(run.label);
  const FigureQuery sticks = stick_query(experiment, run);
  const FigureQuery files =
      query_file("fig5_particle_fields.sql", {{"experiment", experiment}, {"run", run.label}});
  const auto snapshot = pick_snapshot(db, sticks, run, options);
  if (!snapshot) {
    out.missing.push_back({name, "run " + run.label + " has no snapshot in a stick phase"});
    return;
  }
  std::string problem;
  const auto grains = load_grains(db, files, *snapshot, workdir, problem);
  if (!grains) {
    out.missing.push_back({name, "run " + run.label + ": " + problem});
    return;
  }
  Chart chart{
      fmt::format("Fig. 5, {}: snapshot {}, {}", run_title(run), *snapshot, kSlab),
      {map_panel("(a) betweenness centrality b", *grains, grains->b, kBMapLabel, true),
       map_panel("(b) potential energy of the grains' contacts", *grains, grains->pe,
                 "PE (J, log scale)", true),
       map_panel("(c) coordination number", *grains, grains->z_contacts, "contacts", false)},
      1,
      504,
      200};
  out.figures.push_back({name,
                         "Fig. 5: b, potential energy and coordination number of each grain in a "
                         "stick phase; the grains whose centres lie in the middle half of the "
                         "layer's depth, drawn as discs of their radius.",
                         std::move(chart),
                         {sticks, files}});
}

// Fig. 6: the b map of every sample side by side (one per row), on one colour scale.
void fig6(store::Database& db, const std::string& experiment, const std::vector<RunInfo>& runs,
          const std::filesystem::path& workdir, const ReportOptions& options, PaperFigures& out) {
  std::vector<const RunInfo*> samples;
  for (const RunInfo& r : runs) {
    if (!r.sample.empty() && r.protocol == runs.front().protocol) samples.push_back(&r);
  }
  if (samples.empty()) {
    out.not_applicable.push_back({"fig6", "the experiment has no samples I-IV"});
    return;
  }
  std::sort(samples.begin(), samples.end(),
            [](const RunInfo* a, const RunInfo* b) { return a->sample < b->sample; });
  Chart chart{
      "Fig. 6: b of each sample, " + runs.front().protocol + " (" + kSlab + ")", {}, 1, 504, 150};
  std::vector<FigureQuery> queries;
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const RunInfo* run : samples) {
    const FigureQuery sticks = stick_query(experiment, *run);
    const FigureQuery files =
        query_file("fig5_particle_fields.sql", {{"experiment", experiment}, {"run", run->label}});
    const auto snapshot = pick_snapshot(db, sticks, *run, options);
    std::string problem = "no snapshot in a stick phase";
    const auto grains =
        snapshot ? load_grains(db, files, *snapshot, workdir, problem) : std::nullopt;
    if (!grains) {
      out.missing.push_back({"fig6", "sample " + run->sample + ": " + problem});
      continue;
    }
    for (const double b : grains->b) {
      if (b > 0) lo = std::min(lo, b);
      hi = std::max(hi, b);
    }
    chart.panels.push_back(map_panel(fmt::format("sample {} (lx / ly = {:.1f}), snapshot {}",
                                                 run->sample, run->lx / run->ly, *snapshot),
                                     *grains, grains->b, kBMapLabel, true));
    queries.push_back(sticks);
    queries.push_back(files);
  }
  if (chart.panels.empty()) return;
  for (Panel& p : chart.panels) {
    p.discs->min = lo;
    p.discs->max = hi;
  }
  out.figures.push_back({"fig6",
                         "Fig. 6: betweenness maps of samples I-IV on one colour scale, each a "
                         "slab through the middle half of the depth.",
                         std::move(chart), queries});
}

}  // namespace

void map_figures(store::Database& db, const std::string& experiment,
                 const std::vector<RunInfo>& runs, const std::filesystem::path& workdir,
                 const ReportOptions& options, PaperFigures& out) {
  for (const RunInfo& run : runs) fig5(db, experiment, run, workdir, options, out);
  fig6(db, experiment, runs, workdir, options, out);
}

}  // namespace gsx::report
