// analyze: the contact network of every snapshot of one shear segment (gsx::network): per
// snapshot b-bar, b_max, quantiles, z-bar, rattlers, components, mean path, b-bar's parts (the
// connected fraction and the giant component's b-bar), z-bar of the bulk, of load-bearing
// contacts and without rattlers, PE and the cCDF of b;
// per particle b, z and PE in particles/<snapshot>.tsv; with params.vtk, VTK files of every
// snapshot in vtk/ (vtk/snapshot_vtk.hpp). Betweenness is the normalised one of
// networkx (unordered pairs, divided by (N-1)(N-2)/2).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <gsx/network/coordination.hpp>
#include <gsx/network/measures.hpp>
#include <nlohmann/json.hpp>

#include "layer/snapshot_file.hpp"
#include "stages/engine_stages.hpp"
#include "util/atomic_file.hpp"
#include "util/sha256.hpp"
#include "util/tsv.hpp"
#include "vtk/snapshot_vtk.hpp"

namespace gsx::stages {
namespace {

using nlohmann::json;
using util::tsv_number;

std::string ccdf_json(const std::vector<double>& fractions) {
  const auto grid = network::ccdf_grid();
  json points = json::array();
  for (std::size_t k = 0; k < grid.size() && k < fractions.size(); ++k) {
    points.push_back({grid[k], fractions[k]});
  }
  return points.dump();
}

std::string particle_rows(const layer::SnapshotData& snapshot,
                          const network::SnapshotAnalysis& analysis,
                          std::span<const network::ParticleId> particle_of_node) {
  std::string text = util::tsv_line({"particle", "x", "y", "z", "radius", "b", "z_contacts", "pe"});
  const auto& m = analysis.particles;
  for (std::size_t node = 0; node < m.b.size(); ++node) {
    const auto p = particle_of_node[node];
    text +=
        util::tsv_line({std::to_string(p), tsv_number(snapshot.position[p][0]),
                        tsv_number(snapshot.position[p][1]), tsv_number(snapshot.position[p][2]),
                        tsv_number(snapshot.radius[p]), tsv_number(m.b[node]),
                        std::to_string(m.z[node]), m.pe.empty() ? "" : tsv_number(m.pe[node])});
  }
  return text;
}

// b, z and PE per particle of the snapshot (NaN, -1 and NaN on plate grains), for the VTK files.
vtk::ParticleMeasures particle_measures(const layer::SnapshotData& snapshot,
                                        const network::SnapshotAnalysis& analysis,
                                        std::span<const network::ParticleId> particle_of_node) {
  const std::size_t n = snapshot.position.size();
  const auto& m = analysis.particles;
  vtk::ParticleMeasures measures{
      std::vector<double>(n, std::nan("")), std::vector<int>(n, -1),
      m.pe.empty() ? std::vector<double>() : std::vector<double>(n, std::nan(""))};
  for (std::size_t node = 0; node < m.b.size(); ++node) {
    const auto p = particle_of_node[node];
    measures.b[p] = m.b[node];
    measures.z[p] = static_cast<int>(m.z[node]);
    if (!m.pe.empty()) measures.pe[p] = m.pe[node];
  }
  return measures;
}

// vtk/{particles,contacts,box}_<k>.vtp of one snapshot (vtk/snapshot_vtk.hpp).
void write_vtk(StageContext& context, const json& box, std::size_t index,
               const layer::SnapshotData& snapshot, double time,
               const vtk::ParticleMeasures& measures) {
  const vtk::SnapshotVtk files = vtk::snapshot_vtk(
      snapshot, time,
      vtk::layer_cell(snapshot, box.at("lx").get<double>(), box.at("lz").get<double>()), &measures);
  std::filesystem::create_directories(context.directory() / "vtk");
  for (const auto& [kind, text] : files.parts()) {
    context.write_artifact(fmt::format("vtk/{}_{:06}.vtp", kind, index), *text);
  }
}

// The bulk's nodes: gouge grains farther than one largest grain diameter from both plates'
// contact surfaces (the planes one mean plate-grain radius inside the plates' grain centres, as
// for the porosity), whose contacts the plates neither add nor take away. An imported snapshot
// without plate grains has no bulk (every flag 0).
std::vector<std::uint8_t> bulk_nodes(const layer::SnapshotData& snapshot,
                                     std::span<const network::ParticleId> particle_of_node) {
  std::array<double, 2> centre_sum{0, 0};
  std::array<double, 2> radius_sum{0, 0};
  std::array<std::size_t, 2> grains{0, 0};
  double largest_diameter = 0;
  for (std::size_t p = 0; p < snapshot.position.size(); ++p) {
    const int body = snapshot.body[p];
    if (body < 0) {
      largest_diameter = std::max(largest_diameter, 2 * snapshot.radius[p]);
      continue;
    }
    const auto plate = static_cast<std::size_t>(body);
    centre_sum[plate] += snapshot.position[p][1];
    radius_sum[plate] += snapshot.radius[p];
    ++grains[plate];
  }
  std::vector<std::uint8_t> bulk(particle_of_node.size(), 0);
  if (grains[0] == 0 || grains[1] == 0) return bulk;
  const auto n = [](std::size_t count) { return static_cast<double>(count); };
  const double bottom = (centre_sum[0] + radius_sum[0]) / n(grains[0]) + largest_diameter;
  const double top = (centre_sum[1] - radius_sum[1]) / n(grains[1]) - largest_diameter;
  for (std::size_t node = 0; node < bulk.size(); ++node) {
    const double y = snapshot.position[particle_of_node[node]][1];
    bulk[node] = y > bottom && y < top ? 1 : 0;
  }
  return bulk;
}

}  // namespace

void run_analyze_stage(StageContext& context) {
  const auto& shear = context.inputs().at(0);
  const json segment = json::parse(util::read_text_file(shear.directory / "segment.json"));
  const auto& names = segment.at("snapshots");
  const std::size_t first = segment.at("first_snapshot").get<std::size_t>();
  std::string measures = util::tsv_line({"snapshot",
                                         "step",
                                         "time",
                                         "shear_displacement",
                                         "nodes",
                                         "contacts",
                                         "b_mean",
                                         "b_max",
                                         "b_p50",
                                         "b_p90",
                                         "b_p99",
                                         "z_mean",
                                         "rattler_fraction",
                                         "components",
                                         "largest_component",
                                         "mean_path_length",
                                         "connected_fraction",
                                         "b_mean_giant",
                                         "z_bulk",
                                         "bulk_grains",
                                         "z_load_bearing",
                                         "z_non_rattler",
                                         "pe_total",
                                         "b_ccdf_json"});
  std::string particle_index = util::tsv_line({"snapshot", "path", "sha256", "particles"});
  const double shear_start = segment.at("shear_start_time").get<double>();
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (context.stop_requested()) throw StageInterrupted();
    const layer::SnapshotData snapshot =
        layer::read_snapshot(shear.directory / names[k].get<std::string>());
    const auto graph = network::ContactGraph::from_snapshot(snapshot.network);
    const auto betweenness = network::exact_betweenness(graph, {.threads = context.threads()});
    const auto analysis = network::summarize(snapshot.network, graph, betweenness);
    const auto& s = analysis.summary;
    const std::vector<std::uint8_t> bulk = bulk_nodes(snapshot, graph.particle_of_node());
    const auto bulk_grains = std::count(bulk.begin(), bulk.end(), std::uint8_t{1});
    // kBQuantileLevels = {0.1, 0.5, 0.9, 0.99, 0.999}
    measures +=
        util::tsv_line({std::to_string(first + k),
                        std::to_string(snapshot.step),
                        tsv_number(snapshot.time - shear_start),
                        tsv_number(snapshot.shear_displacement),
                        std::to_string(s.nodes),
                        std::to_string(s.contacts),
                        tsv_number(s.b_mean),
                        tsv_number(s.b_max),
                        tsv_number(s.b_quantiles[1]),
                        tsv_number(s.b_quantiles[2]),
                        tsv_number(s.b_quantiles[3]),
                        tsv_number(s.z_mean),
                        tsv_number(s.rattler_fraction_z_below_2),
                        std::to_string(s.components),
                        std::to_string(s.largest_component),
                        tsv_number(s.mean_path_length),
                        tsv_number(s.connected_fraction),
                        tsv_number(s.b_mean_giant),
                        bulk_grains > 0 ? tsv_number(network::mean_degree(graph, bulk)) : "",
                        std::to_string(bulk_grains),
                        s.has_pe ? tsv_number(s.z_load_bearing) : "",
                        tsv_number(s.z_non_rattler),
                        s.has_pe ? tsv_number(s.pe_total) : "",
                        ccdf_json(s.b_ccdf)});
    const std::string name = fmt::format("particles/snapshot_{:06}.tsv", first + k);
    const std::string rows = particle_rows(snapshot, analysis, graph.particle_of_node());
    std::filesystem::create_directories(context.directory() / "particles");
    context.write_artifact(name, rows);
    if (context.params().contains("vtk")) {
      write_vtk(context, context.params().at("vtk"), first + k, snapshot,
                snapshot.time - shear_start,
                particle_measures(snapshot, analysis, graph.particle_of_node()));
    }
    particle_index += util::tsv_line(
        {std::to_string(first + k), name, util::sha256_hex(rows), std::to_string(s.nodes)});
    context.report_progress(static_cast<double>(k + 1) / static_cast<double>(names.size()),
                            fmt::format("snapshot {}", first + k));
    spdlog::info("snapshot {}: b_mean {:.4g}, z_mean {:.3f}, {} contacts", first + k, s.b_mean,
                 s.z_mean, s.contacts);
  }
  context.write_artifact("network.tsv", measures);
  context.add_table("network_measures", "network.tsv");
  context.write_artifact("particle_snapshots.tsv", particle_index);
  context.add_table("particle_snapshots", "particle_snapshots.tsv");
}

}  // namespace gsx::stages
