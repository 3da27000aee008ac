// `gsx network --contacts CONTACTS.csv [--particles PARTICLES.csv | --nodes N] --out DIR`:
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
#include "network_io/input_error.hpp"
#include "network_io/network_outputs.hpp"
#include "network_io/snapshot_files.hpp"

namespace gsx::cli {
namespace {

struct NetworkArguments {
  std::string contacts;
  std::optional<std::string> particles;
  std::optional<std::size_t> nodes;
  std::string out;
  int threads = 0;
  std::size_t sampled_sources = 0;
};

void run_network(const NetworkArguments& args) {
  network_io::SnapshotFiles files;
  try {
    files = network_io::read_snapshot_files(args.contacts, args.particles, args.nodes);
  } catch (const network_io::InputError& e) {
    throw UserError(e.what(), kBadInput);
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
      "Analyse one contact network from CSV files: betweenness b (networkx normalized=True, "
      "unordered pairs), coordination z, potential energy, and the snapshot summary");
  command
      ->add_option("--contacts", args->contacts,
                   "CSV with header i,j[,fn,ft,kn,kt]: one contact per line, 0-based ids")
      ->required();
  auto* particles = command->add_option("--particles", args->particles,
                                        "CSV with header id[,plate]: the particles (nodes)");
  auto* nodes = command->add_option("--nodes", args->nodes, "Number of particles, ids 0..N-1");
  particles->excludes(nodes);
  nodes->excludes(particles);
  command->add_option("--out", args->out, "Output directory (particles.csv, summary.json)")
      ->required();
  command->add_option("--threads", args->threads, "Threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--sample-sources", args->sampled_sources,
                      "Approximate b from this many random sources (default: exact)");
  command->callback([args, &exit_code, particles, nodes] {
    if (particles->count() == 0 && nodes->count() == 0)
      throw UserError("gsx network: give --particles PARTICLES.csv or --nodes N", kUsage);
    run_network(*args);
    exit_code = kOk;
  });
}

}  // namespace gsx::cli
