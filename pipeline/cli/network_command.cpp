// `gsx network --contacts CONTACTS.csv [--particles PARTICLES.csv | --nodes N] --out DIR`, or
// `gsx network --snapshot SNAPSHOT.tsv --out DIR` (a gsx layer snapshot, layer/snapshot_file.hpp):
// analyses one contact network given as files (from gsx or any other DEM code) and writes
// DIR/particles.csv and DIR/summary.json (docs/network.md). Bad input: file, line and reason,
// exit code kBadInput, nothing written.
#include <fmt/format.h>

#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "gsx/network/approximate_betweenness.hpp"
#include "gsx/network/measures.hpp"
#include "layer/snapshot_file.hpp"
#include "network_io/input_error.hpp"
#include "network_io/network_outputs.hpp"
#include "network_io/snapshot_files.hpp"

namespace gsx::cli {
namespace {

struct NetworkArguments {
  std::string snapshot;
  std::string contacts;
  std::optional<std::string> particles;
  std::optional<std::size_t> nodes;
  std::string out;
  int threads = 0;
  std::size_t sampled_sources = 0;
};

// A gsx snapshot as the files `--contacts`/`--particles` would give: ids are its line order.
network_io::SnapshotFiles read_gsx_snapshot(const std::string& path) {
  layer::SnapshotData data;
  try {
    data = layer::read_snapshot(path);
  } catch (const std::runtime_error& e) {
    throw UserError(e.what(), kBadInput);
  }
  network_io::SnapshotFiles files;
  files.snapshot = std::move(data.network);
  files.ids.resize(files.snapshot.particle_count);
  for (std::size_t p = 0; p < files.ids.size(); ++p) files.ids[p] = static_cast<std::uint32_t>(p);
  return files;
}

void run_network(const NetworkArguments& args) {
  network_io::SnapshotFiles files;
  if (!args.snapshot.empty()) {
    files = read_gsx_snapshot(args.snapshot);
  } else {
    try {
      files = network_io::read_snapshot_files(args.contacts, args.particles, args.nodes);
    } catch (const network_io::InputError& e) {
      throw UserError(e.what(), kBadInput);
    }
  }
  const auto graph = network::ContactGraph::from_snapshot(files.snapshot);
  const network::BetweennessOptions threads{.threads = args.threads};
  const network::Betweenness b =
      args.sampled_sources == 0
          ? network::exact_betweenness(graph, threads)
          : network::approximate_betweenness(
                graph, {.sources = args.sampled_sources, .betweenness = threads})
                .estimate;
  const network::SnapshotAnalysis analysis = network::summarize(files.snapshot, graph, b);
  network_io::write_network_outputs(args.out, files, graph, analysis);
  const auto& s = analysis.summary;
  fmt::print("{} nodes, {} contacts, {} components: b_mean {:.6g}, b_max {:.6g}, z_mean {:.4g}{}\n",
             s.nodes, s.contacts, s.components, s.b_mean, s.b_max, s.z_mean,
             args.sampled_sources == 0
                 ? ""
                 : fmt::format(" (b sampled from {} sources)", args.sampled_sources));
}

}  // namespace

void add_network_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<NetworkArguments>();
  auto* command = app.add_subcommand(
      "network",
      "Analyse one contact network from CSV files or a gsx snapshot: betweenness b (networkx "
      "normalized=True, unordered pairs), coordination z, potential energy, and the summary");
  auto* snapshot = command->add_option(
      "--snapshot", args->snapshot,
      "A gsx layer snapshot (snapshots/snapshot_<k>.tsv of a shear stage or gsx simulate)");
  auto* contacts =
      command->add_option("--contacts", args->contacts,
                          "CSV with header i,j[,fn,ft,kn,kt]: one contact per line, 0-based ids");
  snapshot->excludes(contacts);
  auto* particles = command->add_option("--particles", args->particles,
                                        "CSV with header id[,plate]: the particles (nodes)");
  // At most as many as an experiment's particles.count: a wrong N is refused here rather than
  // by an allocation of hundreds of GB.
  auto* nodes =
      command
          ->add_option("--nodes", args->nodes, "Number of particles, ids 0..N-1 (1 to 100000000)")
          ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
  particles->excludes(nodes);
  nodes->excludes(particles);
  particles->excludes(snapshot);
  nodes->excludes(snapshot);
  command->add_option("--out", args->out, "Output directory (particles.csv, summary.json)")
      ->required();
  command->add_option("--threads", args->threads, "Threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--sample-sources", args->sampled_sources,
                      "Approximate b from this many random sources (default: exact)");
  command->callback([args, &exit_code, snapshot, contacts, particles, nodes] {
    if (snapshot->count() == 0 && contacts->count() == 0)
      throw UserError("gsx network: give --snapshot SNAPSHOT.tsv or --contacts CONTACTS.csv",
                      kUsage);
    if (contacts->count() != 0 && particles->count() == 0 && nodes->count() == 0)
      throw UserError("gsx network: give --particles PARTICLES.csv or --nodes N", kUsage);
    run_network(*args);
    exit_code = kOk;
  });
}

}  // namespace gsx::cli
